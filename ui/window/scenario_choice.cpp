// The source and scenario choosers and what choosing does (scenario_choice.hpp).
#include "ui/window/scenario_choice.hpp"

#include <QAction>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QToolBar>
#include <algorithm>

#include "app/config/object_database.hpp"
#include "app/config/scenario_catalog.hpp"
#include "app/config/scenario_file.hpp"
#include "app/vision/object_targets.hpp"
#include "ui/model/recording_session.hpp"
#include "ui/model/run_controller.hpp"
#include "ui/model/signal_catalog.hpp"
#include "ui/panels/camera_view.hpp"
#include "ui/window/hardware_workflow.hpp"
#include "ui/window/recordings_workflow.hpp"
#include "ui/window/run_control.hpp"
#include "ui/window/run_status.hpp"
#include "ui/window/window_parts.hpp"
#include "ui/window/window_widgets.hpp"

namespace handover::ui {

ScenarioChoice::ScenarioChoice(WindowParts& parts) : parts_(parts) {}

void ScenarioChoice::buildChoosers(QToolBar& bar) {
  buildSourceChooser(bar);
  buildScenarioChoosers(bar);
}

void ScenarioChoice::buildSourceChooser(QToolBar& bar) {
  source_ = new QComboBox(&bar);
  source_->setObjectName(QStringLiteral("source"));
  source_->addItems({QStringLiteral("Simulated"), QStringLiteral("Recording"),
                     QStringLiteral("Hardware profile")});
  setComboItemEnabled(source_, 0, true, QStringLiteral("The simulated world (drivers/sim)"));
  setComboItemEnabled(source_, 1, true,
                      QStringLiteral("A recorded run (CSV + JSON sidecar): replay it, tune any "
                                     "parameter on it (what-if), compare runs"));
  setComboItemEnabled(
      source_, 2, true,
      QStringLiteral("A hardware profile (resources/hardware/*.json): the WSG grippers, "
                     "SUNTouch fingertips and RGB-D camera it names (the arm is "
                     "simulated); Start connects them and runs in real time (docs/hardware.md)"));
  source_->setToolTip(QStringLiteral("Where the run's data come from"));
  connect(source_, qOverload<int>(&QComboBox::activated), this, [this](int index) {
    RecordingsWorkflow& recordings = *parts_.recordings;
    HardwareWorkflow& hardware = *parts_.hardware;
    if (index == 1 && !parts_.session.isOpen()) {
      recordings.openAction()->trigger();
    } else if (index == 2 && !hardware.chosen()) {
      const QString path =
          QFileDialog::getOpenFileName(&parts_.window, QStringLiteral("Open a hardware profile"),
                                       parts_.options.resources + QStringLiteral("/hardware"),
                                       QStringLiteral("Hardware profiles (*.json)"));
      if (!path.isEmpty()) hardware.openHardwareProfile(path);
    } else if (index == 0) {
      if (parts_.session.isOpen()) recordings.closeRecording();
      if (hardware.chosen()) hardware.closeHardwareProfile();
    }
    showCurrentSource();
  });
  bar.addWidget(new QLabel(QStringLiteral(" Source "), &bar));
  bar.addWidget(source_);
}

void ScenarioChoice::buildScenarioChoosers(QToolBar& bar) {
  scenario_ = new QComboBox(&bar);
  scenario_->setObjectName(QStringLiteral("scenario"));
  scenario_->setToolTip(QStringLiteral("A shipped scenario (resources/scenarios) or a file"));
  scenario_->setMinimumContentsLength(16);
  for (const app::ShippedScenario& s : parts_.catalog.shipped()) {
    scenario_->addItem(QString::fromStdString(s.name), s.fileName);
    scenario_->setItemData(scenario_->count() - 1, QString::fromStdString(s.description),
                           Qt::ToolTipRole);
  }
  scenarioGroup_ = {bar.addWidget(new QLabel(QStringLiteral("  Scenario "), &bar)),
                    bar.addWidget(scenario_)};

  task_ = new QComboBox(&bar);
  task_->setObjectName(QStringLiteral("task"));
  task_->setToolTip(
      QStringLiteral("The task; with the object it picks a shipped scenario or "
                     "composes one from the task's template"));
  for (const std::string& task : app::scenarioTaskNames()) {
    task_->addItem(taskLabel(task), QString::fromStdString(task));
  }
  object_ = new QComboBox(&bar);
  object_->setObjectName(QStringLiteral("object"));
  object_->setToolTip(QStringLiteral("The object (resources/objects.json, Table 1)"));
  for (const app::ObjectSpec& o : parts_.objects.objects()) {
    object_->addItem(
        QStringLiteral("%1 — %2").arg(QString::fromStdString(o.id), QString::fromStdString(o.name)),
        QString::fromStdString(o.id));
  }
  scenarioGroup_.push_back(bar.addWidget(new QLabel(QStringLiteral("  Task "), &bar)));
  scenarioGroup_.push_back(bar.addWidget(task_));
  scenarioGroup_.push_back(bar.addWidget(new QLabel(QStringLiteral(" Object "), &bar)));
  scenarioGroup_.push_back(bar.addWidget(object_));
  connect(scenario_, qOverload<int>(&QComboBox::activated), this, [this](int index) {
    const QString key = scenario_->itemData(index).toString();
    if (key == QLatin1String("composed")) return;
    if (QFileInfo(key).isAbsolute()) {
      openScenarioFile(key);
    } else {
      selectShippedScenario(key);
    }
  });
  const auto onTaskOrObject = [this] {
    if (selecting_) return;
    selectTaskAndObject(task_->currentData().toString().toStdString(),
                        object_->currentData().toString().toStdString());
  };
  connect(task_, qOverload<int>(&QComboBox::activated), this, onTaskOrObject);
  connect(object_, qOverload<int>(&QComboBox::activated), this, onTaskOrObject);
}

bool ScenarioChoice::selectShippedScenario(const QString& fileName) {
  for (const app::ShippedScenario& s : parts_.catalog.shipped()) {
    if (s.fileName != fileName) continue;
    ScenarioSelection selection;
    try {
      selection.json = app::readJsonObjectFile(s.path);
    } catch (const std::exception& error) {
      parts_.status->showBanner(QString::fromUtf8(error.what()), true);
      return false;
    }
    selection.label = QString::fromStdString(s.name);
    selection.origin = s.path;
    selection.file = s.path;
    selection.comboKey = s.fileName;
    selection.task = s.task;
    selection.object = s.object;
    applySelection(std::move(selection));
    return true;
  }
  parts_.status->showBanner(QStringLiteral("%1: no such shipped scenario in %2/scenarios")
                                .arg(fileName, parts_.options.resources),
                            true);
  return false;
}

bool ScenarioChoice::selectTaskAndObject(const std::string& task, const std::string& object) {
  const app::ComposedScenario composed = parts_.catalog.compose(task, object);
  if (!composed.available) {
    parts_.status->showBanner(
        QStringLiteral("%1 × %2 is not available: %3")
            .arg(taskLabel(task), QString::fromStdString(object), composed.reason),
        true);
    showSelectionInChoosers();  // the choosers go back to what runs next
    return false;
  }
  for (const app::ShippedScenario& s : parts_.catalog.shipped()) {
    if (s.task == task && s.object == object) return selectShippedScenario(s.fileName);
  }
  ScenarioSelection selection;
  selection.label = composed.json.value(QStringLiteral("name")).toString();
  selection.origin = composed.origin;
  selection.comboKey = QStringLiteral("composed");
  selection.task = task;
  selection.object = object;
  selection.json = composed.json;
  applySelection(std::move(selection));
  return true;
}

bool ScenarioChoice::openScenarioFile(const QString& path) {
  try {
    const QJsonObject json = app::readJsonObjectFile(path);
    const drivers::sim::ScenarioSpec spec = app::loadScenario(json, path, parts_.objects);
    ScenarioSelection selection;
    selection.label = QString::fromStdString(spec.name);
    selection.origin = path;
    selection.file = QFileInfo(path).absoluteFilePath();
    selection.comboKey = selection.file;
    selection.task = drivers::sim::taskKindName(spec.task);
    selection.object = spec.object.id;
    selection.json = json;
    if (scenario_->findData(selection.file) < 0) {
      scenario_->addItem(QStringLiteral("file: %1").arg(QFileInfo(path).fileName()),
                         selection.file);
      scenario_->setItemData(scenario_->count() - 1, selection.file, Qt::ToolTipRole);
    }
    applySelection(std::move(selection));
    return true;
  } catch (const std::exception& error) {
    parts_.status->showBanner(QString::fromUtf8(error.what()), true);
    return false;
  }
}

void ScenarioChoice::applySelection(ScenarioSelection selection) {
  if (parts_.session.isOpen()) parts_.session.close();  // back to the simulated world
  parts_.hardware->forget();
  showCurrentSource();
  selection_ = std::move(selection);
  showSelectionInChoosers();
  parts_.window.setWindowTitle(QStringLiteral("Handover Studio — %1").arg(selection_.label));
  if (!parts_.controller.running()) {
    // Show the run's columns already (one per robot) so the window is ready to start.
    const drivers::sim::ScenarioSpec spec =
        app::loadScenario(selection_.json, selection_.origin, parts_.objects);
    const int robots = std::min<int>(static_cast<int>(spec.robots.size()), app::kMaxRobots);
    const auto machines = machinesOfTask(selection_.task, robots);
    QStringList titles;
    for (int r = 0; r < robots; ++r) {
      QStringList roles;
      for (const app::MachineKind m : machines[static_cast<std::size_t>(r)]) {
        roles << machineRoleLabel(m);
      }
      titles << QStringLiteral("robot %1 — %2, %3")
                    .arg(r)
                    .arg(QString::fromStdString(spec.robots[static_cast<std::size_t>(r)].robot),
                         roles.join(QStringLiteral(", then ")));
    }
    parts_.run->resetRunViews(robots, machines, titles);
    // robots[0] servos through its eye-in-hand camera as the H2R robot and the R2R receiver.
    if (app::taskServosThroughCamera(spec.task)) {
      parts_.camera->clear();
    } else {
      parts_.camera->setNoCamera(
          QStringLiteral("No eye-in-hand camera in this task (the H2R robot and the R2R "
                         "receiver carry one)"));
    }
  }
  parts_.status->showBanner(QString(), false);
}

void ScenarioChoice::showSelectionInChoosers() {
  selecting_ = true;
  if (selection_.comboKey == QLatin1String("composed")) {
    // A composed scenario is an entry of its own (replaced by the next one).
    const int existing = scenario_->findData(selection_.comboKey);
    if (existing >= 0) scenario_->removeItem(existing);
    scenario_->addItem(QStringLiteral("%1 (composed)").arg(selection_.label), selection_.comboKey);
    scenario_->setItemData(scenario_->count() - 1, selection_.origin, Qt::ToolTipRole);
  }
  scenario_->setCurrentIndex(scenario_->findData(selection_.comboKey));
  task_->setCurrentIndex(task_->findData(QString::fromStdString(selection_.task)));
  object_->setCurrentIndex(object_->findData(QString::fromStdString(selection_.object)));
  selecting_ = false;
}

int ScenarioChoice::currentSourceIndex() const {
  if (parts_.session.isOpen()) return 1;
  return parts_.hardware->chosen() ? 2 : 0;
}

void ScenarioChoice::showCurrentSource() {
  source_->setCurrentIndex(currentSourceIndex());
}

void ScenarioChoice::showSource(int index) {
  source_->setCurrentIndex(index);
}

void ScenarioChoice::showRunState(bool running, bool connecting) {
  const bool hardware = parts_.hardware->chosen();
  source_->setEnabled(!running && !connecting);
  source_->setCurrentIndex(currentSourceIndex());
  const bool simulated = !running && !connecting && !hardware;
  for (QAction* item : scenarioGroup_) item->setVisible(!hardware);
  scenario_->setEnabled(simulated);
  task_->setEnabled(simulated);
  object_->setEnabled(simulated);
}

}  // namespace handover::ui
