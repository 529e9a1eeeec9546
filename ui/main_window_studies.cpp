// MainWindow, the researcher's side: opening recordings (menu, source chooser, drag and drop)
// with the timeline and the what-if re-runs, the compare overlay, and seed batches.
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMimeData>
#include <QToolBar>
#include <QUrl>
#include <algorithm>
#include <cmath>

#include "app/config/scenario_file.hpp"
#include "app/recording/recording_format.hpp"
#include "app/runtime/machine_kind.hpp"
#include "ui/main_window.hpp"
#include "ui/panels/batch_panel.hpp"
#include "ui/panels/camera_view.hpp"
#include "ui/panels/compare_panel.hpp"
#include "ui/panels/cursor_readout.hpp"
#include "ui/panels/timeline_bar.hpp"
#include "ui/panels/what_if_panel.hpp"
#include "ui/plots/limit_surface_plot.hpp"
#include "ui/plots/time_plots.hpp"

namespace handover::ui {
namespace {

bool isRecordingFile(const QString& path) {
  return path.endsWith(QStringLiteral(".csv"), Qt::CaseInsensitive);
}

}  // namespace

void MainWindow::buildStudies(QDockWidget* tabbedWith) {
  openRecordingAction_ = new QAction(QStringLiteral("Open recording…"), this);
  openRecordingAction_->setObjectName(QStringLiteral("openRecording"));
  openRecordingAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  openRecordingAction_->setStatusTip(
      QStringLiteral("Open a recorded run (CSV + sidecar): replay it, tune on it, compare"));
  openRecordingAction_->setToolTip(QStringLiteral("%1 (%2)").arg(
      openRecordingAction_->statusTip(),
      openRecordingAction_->shortcut().toString(QKeySequence::NativeText)));
  addAction(openRecordingAction_);
  connect(openRecordingAction_, &QAction::triggered, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, QStringLiteral("Open recording"), recordFolder_,
                                     QStringLiteral("Recordings (*.csv)"));
    if (!path.isEmpty()) openRecording(path);
  });

  timeline_ = new TimelineBar(this);
  timelineBar_ = new QToolBar(QStringLiteral("Timeline"), this);
  timelineBar_->setObjectName(QStringLiteral("timelineToolBar"));
  timelineBar_->setMovable(false);
  timelineBar_->addWidget(timeline_);
  addToolBar(Qt::BottomToolBarArea, timelineBar_);
  timelineBar_->setVisible(false);
  connect(timeline_, &TimelineBar::playToggled, this, [this](bool playing) {
    if (playing) {
      plots_->setFollowing(true);  // the view scrolls with the playhead
      pauseAction_->setChecked(false);
      playClock_.restart();
    }
    session_->setPlaying(playing);
  });
  connect(timeline_, &TimelineBar::seekRequested, session_, &RecordingSession::seek);
  connect(timeline_, &TimelineBar::speedChosen, session_, &RecordingSession::setSpeed);
  connect(timeline_, &TimelineBar::closeRequested, this, &MainWindow::closeRecording);
  connect(session_, &RecordingSession::playheadMoved, this, &MainWindow::onPlayhead);
  connect(session_, &RecordingSession::playingChanged, timeline_, &TimelineBar::setPlaying);
  connect(session_, &RecordingSession::closed, this, [this] {
    timelineBar_->setVisible(false);
    store_.setRetention(SignalStore::kLiveRetention);
    plots_->clearGhost();
    whatIf_->showIdle(QStringLiteral("No recording open."));
    source_->setCurrentIndex(currentSourceIndex());
  });
  connect(session_, &RecordingSession::whatIfStarted, this,
          [this] { whatIf_->showRunning(QStringLiteral("the changed parameters")); });
  connect(session_, &RecordingSession::whatIfFinished, this, &MainWindow::onWhatIfFinished);
  connect(parameters_, &ParameterSet::changed, this, &MainWindow::onParametersChangedForWhatIf);

  whatIf_ = new WhatIfPanel(this);
  compare_ = new ComparePanel(this);
  batchPanel_ = new BatchPanel(this);
  whatIfDock_ = addDock(whatIf_, QStringLiteral("What-if"), QStringLiteral("whatIfDock"),
                        Qt::BottomDockWidgetArea);
  auto* compareDock = addDock(compare_, QStringLiteral("Compare"), QStringLiteral("compareDock"),
                              Qt::BottomDockWidgetArea);
  auto* batchDock = addDock(batchPanel_, QStringLiteral("Batch"), QStringLiteral("batchDock"),
                            Qt::BottomDockWidgetArea);
  tabifyDockWidget(tabbedWith, whatIfDock_);
  tabifyDockWidget(whatIfDock_, compareDock);
  tabifyDockWidget(compareDock, batchDock);
  connect(whatIf_, &WhatIfPanel::transitionActivated, this, [this](double t) {
    setViewPaused(true);
    plots_->centreOn(t);
    plots_->setCursorTime(t);
  });

  connect(compare_, &ComparePanel::openRecordingRequested, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, QStringLiteral("Overlay a recording"), recordFolder_,
                                     QStringLiteral("Recordings (*.csv)"));
    if (!path.isEmpty()) overlayRecording(path);
  });
  connect(compare_, &ComparePanel::lastRunRequested, this, &MainWindow::overlayLastRun);
  connect(compare_, &ComparePanel::alignmentChosen, this, &MainWindow::alignOverlayAt);
  connect(compare_, &ComparePanel::clearRequested, this, &MainWindow::clearOverlay);
  connect(controller_, &RunController::stateChanged, this, [this] {
    if (controller_->state() == RunController::State::Finished && !controller_->running()) {
      takeLiveRunSnapshot();
    }
  });

  connect(batchPanel_, &BatchPanel::runRequested, this, &MainWindow::runBatch);
  connect(batchPanel_, &BatchPanel::cancelRequested, batch_, &BatchController::cancel);
  connect(batchPanel_, &BatchPanel::openRunRequested, this, &MainWindow::openRecording);
  connect(batchPanel_, &BatchPanel::saveRequested, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, QStringLiteral("Save batch report"),
                                                      QStringLiteral("batch-report.json"),
                                                      QStringLiteral("Reports (*.json)"));
    if (path.isEmpty()) return;
    if (const std::optional<QString> error = batch_->saveReport(path)) {
      showBanner(*error, true);
    } else {
      showBanner(QStringLiteral("batch report saved to %1").arg(path), false);
    }
  });
  connect(batch_, &BatchController::progressed, batchPanel_, &BatchPanel::setProgress);
  connect(batch_, &BatchController::batchFinished, this, &MainWindow::onBatchFinished);
}

// --- recordings ------------------------------------------------------------------------

bool MainWindow::openRecording(const QString& csvPath) {
  if (controller_->running() || controller_->connecting()) {
    showBanner(QStringLiteral("Stop the run before opening a recording (%1)").arg(csvPath), true);
    return false;
  }
  // The reader's verdict first: a file it refuses changes nothing.
  if (const std::optional<QString> error = session_->open(csvPath)) {
    showBanner(*error, true);
    return false;
  }
  hardware_.reset();  // a recording is the source now
  const app::Recording& recording = session_->recording();
  const app::RunMetadata& meta = recording.metadata();
  const int robots = std::clamp(meta.robotCount, 1, app::kMaxRobots);
  const RecordedColumns columns = recordedColumns(meta);
  plots_->configure(columns.machines, columns.titles);
  overlay_.reset();
  compare_->setStatus(QStringLiteral("No overlay."));
  limitSurface_->configure(
      robots, std::make_shared<const core::LimitSurfaceCurves>(meta.parameters.pressureExponent));
  cursor_->configure(robots);
  camera_->setNoCamera(QStringLiteral("A recording keeps no camera images"));

  // The recording's parameters in the panel (not a what-if: that starts with the next change).
  loadingRecording_ = true;
  const std::optional<QString> refused =
      parameters_->setAll(recording.parameters(), QStringLiteral("the recording %1").arg(csvPath));
  loadingRecording_ = false;
  plots_->setParameters(parameters_->values());

  const QString software = QString::fromStdString(recording.sidecar.softwareVersion);
  const QString source =
      QStringLiteral("%1 · %2 (%3, object %4) · software %5")
          .arg(QFileInfo(csvPath).fileName(), QString::fromStdString(meta.scenarioName),
               QString::fromStdString(meta.task), QString::fromStdString(meta.object),
               software.isEmpty() ? QStringLiteral("?") : software);
  setWindowTitle(
      QStringLiteral("Handover Studio — %1 (recording %2)")
          .arg(QString::fromStdString(meta.scenarioName), QFileInfo(csvPath).fileName()));
  timeline_->setRange(session_->startTime(), session_->endTime());
  timeline_->setPlayhead(session_->playhead());
  timeline_->setPlaying(false);
  timeline_->setSource(source);
  timelineBar_->setVisible(true);
  source_->setCurrentIndex(1);
  plots_->showRange(session_->startTime(), session_->endTime());
  pauseAction_->setChecked(true);
  whatIf_->showIdle(QStringLiteral("Recording %1: move any parameter to replay it with the "
                                   "changed set (drawn hatched under the recorded states).")
                        .arg(QFileInfo(csvPath).fileName()));

  QStringList notes;
  notes << QStringLiteral("Recording %1: %2 rows, %3 s.")
               .arg(source)
               .arg(recording.records.size())
               .arg(session_->endTime() - session_->startTime(), 0, 'f', 2);
  if (recording.truncated) {
    notes << QStringLiteral(
                 "Warning: truncated recording, shown up to its last complete row (line "
                 "%1 was cut off).")
                 .arg(recording.truncatedLine - 1);
  }
  for (const std::string& w : recording.warnings) notes << QString::fromStdString(w);
  if (refused) notes << QStringLiteral("Its parameters were not all loaded: %1").arg(*refused);
  const bool warn = recording.truncated || !recording.warnings.empty() || refused.has_value();
  showBanner(notes.join(QStringLiteral(" ")), warn);
  return true;
}

void MainWindow::closeRecording() {
  if (!session_->isOpen()) return;
  applySelection(selection_);  // closes the session; the scenario's columns again
  setViewPaused(false);
}

void MainWindow::onPlayhead(double time) {
  timeline_->setPlayhead(time);
  if (!plots_->following()) plots_->setCursorTime(time);
  cursor_->showAt(time);
}

void MainWindow::onParametersChangedForWhatIf() {
  if (loadingRecording_ || !session_->isOpen()) return;
  const std::vector<ParameterDifference> changes =
      parameters_->differences(session_->recording().parameters(), parameters_->values());
  if (changes.empty()) {
    session_->clearWhatIf();
    plots_->clearGhost();
    whatIf_->showIdle(QStringLiteral("The recorded parameters: nothing to replay."));
    return;
  }
  QStringList parts;
  for (const ParameterDifference& d : changes) {
    parts << QStringLiteral("%1 %2 → %3")
                 .arg(QString::fromStdString(d.key))
                 .arg(d.before, 0, 'g', 6)
                 .arg(d.after, 0, 'g', 6);
  }
  session_->requestWhatIf(parameters_->values(), parts.join(QStringLiteral(", ")));
  whatIf_->showRunning(parts.join(QStringLiteral(", ")));
  whatIfDock_->raise();  // the list of what moved
}

void MainWindow::onWhatIfFinished() {
  const WhatIfResult* result = session_->whatIf();
  if (result == nullptr) {
    plots_->clearGhost();
    return;
  }
  std::vector<TimePlots::GhostTransition> transitions;
  for (const app::RecordedEvent& t : result->replayedTransitions) {
    transitions.push_back(
        {t.time, t.robot,
         QStringLiteral("what-if t = %1 s  robot %2\n%3 %4 → %5\nguard: %6")
             .arg(QString::number(t.time, 'f', 3))
             .arg(t.robot)
             .arg(QString::fromStdString(t.machine), QString::fromStdString(t.from),
                  QString::fromStdString(t.to), QString::fromStdString(t.guard))});
  }
  plots_->setGhost(result->states, std::move(transitions));
  whatIf_->showResult(*result);
}

// --- compare -----------------------------------------------------------------------------

void MainWindow::takeLiveRunSnapshot() {
  if (store_.empty()) return;
  lastLiveRun_ = snapshotOf(store_, *log_, parameters_->values(),
                            QStringLiteral("last live run, %1").arg(selection_.label));
  compare_->setLastRunAvailable(true, QString());
}

std::vector<LogEntry> MainWindow::currentTransitions() const {
  std::vector<LogEntry> transitions;
  if (session_->isOpen()) {
    // The whole recording, whatever the playhead.
    for (const app::RecordedEvent& e : session_->recording().events()) {
      if (e.kind != app::RuntimeEvent::Kind::Transition) continue;
      if (const std::optional<LogEntry> entry = logEntryOf(e)) transitions.push_back(*entry);
    }
    return transitions;
  }
  for (const LogEntry& e : log_->entries()) {
    if (e.kind == LogEntry::Kind::Transition) transitions.push_back(e);
  }
  return transitions;
}

core::ControlParameters MainWindow::currentRunParameters() const {
  return session_->isOpen() ? session_->recording().parameters() : parameters_->values();
}

bool MainWindow::overlayRecording(const QString& csvPath) {
  try {
    const app::Recording recording = app::readRecording(csvPath);
    overlay_ =
        snapshotOf(recording, QStringLiteral("recording %1").arg(QFileInfo(csvPath).fileName()));
  } catch (const std::exception& error) {
    showBanner(QString::fromUtf8(error.what()), true);
    return false;
  }
  applyOverlay(QString());
  return true;
}

bool MainWindow::overlayLastRun() {
  if (!lastLiveRun_) {
    showBanner(QStringLiteral("No live run has finished yet: run one, then compare"), true);
    return false;
  }
  overlay_ = *lastLiveRun_;
  applyOverlay(QString());
  return true;
}

bool MainWindow::alignOverlayAt(const QString& transitionKey) {
  if (!overlay_) return false;
  applyOverlay(transitionKey);
  return true;
}

void MainWindow::clearOverlay() {
  overlay_.reset();
  plots_->clearOverlay();
  compare_->setAlignments({}, QString());
  compare_->setDifferences({});
  compare_->setStatus(QStringLiteral("No overlay."));
}

void MainWindow::applyOverlay(const QString& preferredKey) {
  const std::vector<LogEntry> mine = currentTransitions();
  const QStringList keys = commonTransitionKeys(mine, overlay_->transitions);
  QString key = preferredKey;
  if (!keys.contains(key)) {
    key.clear();
    for (const QString& k : keys) {
      if (k.contains(QStringLiteral("Release"))) {
        key = k;
        break;
      }
    }
    if (key.isEmpty() && !keys.isEmpty()) key = keys.front();
  }
  overlayOffset_ = 0.0;
  if (!key.isEmpty()) {
    overlayOffset_ = *transitionTime(mine, key) - *transitionTime(overlay_->transitions, key);
  }
  plots_->setOverlay(*overlay_, overlayOffset_);
  compare_->setAlignments(keys, key);
  compare_->setDifferences(parameters_->differences(currentRunParameters(), overlay_->parameters));
  compare_->setStatus(
      key.isEmpty()
          ? QStringLiteral("Overlay: %1 (dashed), not aligned: the runs share no transition.")
                .arg(overlay_->label)
          : QStringLiteral("Overlay: %1 (dashed), aligned at its first %2: drawn %3 s shifted.")
                .arg(overlay_->label, key)
                .arg(overlayOffset_, 0, 'f', 3));
}

// --- batches -----------------------------------------------------------------------------

bool MainWindow::runBatch(int seeds, int jobs) {
  app::SeedBatchOptions options;
  try {
    options.scenario = app::loadScenario(selection_.json, selection_.origin, objects_);
  } catch (const std::exception& error) {
    showBanner(QString::fromUtf8(error.what()), true);
    return false;
  }
  options.parameters = parameters_->values();
  options.scenarioFile = selection_.file.isEmpty() ? selection_.origin : selection_.file;
  options.firstSeed = options.scenario.seed;
  options.seeds = seeds;
  options.jobs = jobs;
  if (const std::optional<QString> refusal =
          batch_->start(options, parameters_->schema().toJson(options.parameters))) {
    showBanner(*refusal, true);
    return false;
  }
  batchPanel_->setRunning(true);
  batchPanel_->setProgress(0, seeds);
  showBanner(QStringLiteral("Batch of %1 seeds of %2 started (%3 jobs)")
                 .arg(seeds)
                 .arg(selection_.label)
                 .arg(jobs),
             false);
  return true;
}

void MainWindow::onBatchFinished() {
  batchPanel_->setRunning(false);
  if (const app::SeedBatchResult* result = batch_->result()) {
    batchPanel_->setProgress(static_cast<int>(result->runs.size()), batch_->total());
    batchPanel_->showResult(*result);
  } else {
    batchPanel_->showError(batch_->error());
    showBanner(QStringLiteral("The batch stopped: %1").arg(batch_->error()), true);
  }
}

// --- drag and drop -----------------------------------------------------------------------

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const QMimeData* mime = event->mimeData();
  if (mime->hasUrls() && !mime->urls().isEmpty() &&
      isRecordingFile(mime->urls().front().toLocalFile())) {
    event->acceptProposedAction();
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (urls.isEmpty()) return;
  const QString path = urls.front().toLocalFile();
  if (!isRecordingFile(path)) return;
  event->acceptProposedAction();
  openRecording(path);
}

}  // namespace handover::ui
