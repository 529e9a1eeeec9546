// Starting a seed batch from the window and showing what it finds (batch_workflow.hpp).
#include "ui/window/batch_workflow.hpp"

#include <QDockWidget>
#include <QFileDialog>
#include <optional>

#include "app/config/scenario_file.hpp"
#include "ui/main_window.hpp"
#include "ui/model/batch_controller.hpp"
#include "ui/model/parameter_set.hpp"
#include "ui/panels/batch_panel.hpp"
#include "ui/window/recordings_workflow.hpp"
#include "ui/window/run_status.hpp"
#include "ui/window/scenario_choice.hpp"
#include "ui/window/window_parts.hpp"
#include "ui/window/window_widgets.hpp"

namespace handover::ui {

BatchWorkflow::BatchWorkflow(WindowParts& parts) : parts_(parts) {}

QDockWidget* BatchWorkflow::buildDock() {
  BatchController* batch = &parts_.batch;
  batchPanel_ = new BatchPanel(&parts_.window);
  auto* dock = addPanelDock(parts_.window, batchPanel_, QStringLiteral("Batch"),
                            QStringLiteral("batchDock"), Qt::BottomDockWidgetArea);
  connect(batchPanel_, &BatchPanel::runRequested, this, &BatchWorkflow::runBatch);
  connect(batchPanel_, &BatchPanel::cancelRequested, batch, &BatchController::cancel);
  connect(batchPanel_, &BatchPanel::openRunRequested, parts_.recordings,
          &RecordingsWorkflow::openRecording);
  connect(batchPanel_, &BatchPanel::saveRequested, this, [this, batch] {
    const QString path = QFileDialog::getSaveFileName(
        &parts_.window, QStringLiteral("Save batch report"), QStringLiteral("batch-report.json"),
        QStringLiteral("Reports (*.json)"));
    if (path.isEmpty()) return;
    if (const std::optional<QString> error = batch->saveReport(path)) {
      parts_.status->showBanner(*error, true);
    } else {
      parts_.status->showBanner(QStringLiteral("batch report saved to %1").arg(path), false);
    }
  });
  connect(batch, &BatchController::progressed, batchPanel_, &BatchPanel::setProgress);
  connect(batch, &BatchController::batchFinished, this, &BatchWorkflow::onBatchFinished);
  return dock;
}

bool BatchWorkflow::runBatch(int seeds, int jobs) {
  const ScenarioSelection& selection = parts_.scenarios->selection();
  app::SeedBatchOptions options;
  try {
    options.scenario = app::loadScenario(selection.json, selection.origin, parts_.objects);
  } catch (const std::exception& error) {
    parts_.status->showBanner(QString::fromUtf8(error.what()), true);
    return false;
  }
  options.parameters = parts_.parameters.values();
  options.scenarioFile = selection.file.isEmpty() ? selection.origin : selection.file;
  options.firstSeed = options.scenario.seed;
  options.seeds = seeds;
  options.jobs = jobs;
  if (const std::optional<QString> refusal =
          parts_.batch.start(options, parts_.parameters.schema().toJson(options.parameters))) {
    parts_.status->showBanner(*refusal, true);
    return false;
  }
  batchPanel_->setRunning(true);
  batchPanel_->setProgress(0, seeds);
  parts_.status->showBanner(QStringLiteral("Batch of %1 seeds of %2 started (%3 jobs)")
                                .arg(seeds)
                                .arg(selection.label)
                                .arg(jobs),
                            false);
  return true;
}

void BatchWorkflow::onBatchFinished() {
  BatchController& batch = parts_.batch;
  batchPanel_->setRunning(false);
  if (const app::SeedBatchResult* result = batch.result()) {
    batchPanel_->setProgress(static_cast<int>(result->runs.size()), batch.total());
    batchPanel_->showResult(*result);
  } else {
    batchPanel_->showError(batch.error());
    parts_.status->showBanner(QStringLiteral("The batch stopped: %1").arg(batch.error()), true);
  }
}

}  // namespace handover::ui
