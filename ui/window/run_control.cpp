// Run control: the run's actions and their toolbar, starting and ending a run, the enabled state
// of the controls, and the 60 Hz frame (run_control.hpp).
#include "ui/window/run_control.hpp"

#include <QAction>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLabel>
#include <QToolBar>
#include <QToolButton>
#include <algorithm>
#include <iterator>

#include "app/config/scenario_file.hpp"
#include "ui/main_window.hpp"
#include "ui/model/event_log.hpp"
#include "ui/model/parameter_set.hpp"
#include "ui/model/recording_session.hpp"
#include "ui/model/run_controller.hpp"
#include "ui/model/signal_store.hpp"
#include "ui/panels/camera_view.hpp"
#include "ui/panels/cursor_readout.hpp"
#include "ui/panels/event_log_view.hpp"
#include "ui/plots/limit_surface_plot.hpp"
#include "ui/plots/time_plots.hpp"
#include "ui/window/hardware_workflow.hpp"
#include "ui/window/recordings_workflow.hpp"
#include "ui/window/run_status.hpp"
#include "ui/window/scenario_choice.hpp"
#include "ui/window/window_parts.hpp"
#include "ui/window/window_settings.hpp"
#include "ui/window/window_widgets.hpp"

namespace handover::ui {
namespace {

constexpr int kFrameIntervalMs = 16;  // the view's 60 Hz

// The speed chooser's entries, in order.
const app::RunSpeed kChoosableRunSpeeds[] = {app::RunSpeed::RealTime, app::RunSpeed::Double,
                                             app::RunSpeed::Quintuple,
                                             app::RunSpeed::AsFastAsPossible};

QString runSpeedLabel(app::RunSpeed speed) {
  switch (speed) {
    case app::RunSpeed::RealTime:
      return QStringLiteral("Real time");
    case app::RunSpeed::Double:
      return QStringLiteral("2×");
    case app::RunSpeed::Quintuple:
      return QStringLiteral("5×");
    case app::RunSpeed::AsFastAsPossible:
      return QStringLiteral("As fast as possible");
  }
  return {};
}

int runSpeedIndex(app::RunSpeed speed) {
  return static_cast<int>(
      std::find(std::begin(kChoosableRunSpeeds), std::end(kChoosableRunSpeeds), speed) -
      std::begin(kChoosableRunSpeeds));
}

}  // namespace

RunControl::RunControl(WindowParts& parts) : parts_(parts) {}

void RunControl::buildActions() {
  MainWindow& window = parts_.window;
  const auto make = [&window](const QString& name, const QString& text, const QKeySequence& key,
                              const QString& tip) {
    auto* a = new QAction(text, &window);
    a->setObjectName(name);
    a->setShortcut(key);
    a->setToolTip(QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
    a->setStatusTip(tip);
    window.addAction(a);
    return a;
  };
  RunActions& a = actions_;
  a.start = make(QStringLiteral("start"), QStringLiteral("▶ Start"), QKeySequence(Qt::Key_F5),
                 QStringLiteral("Start the selected scenario"));
  a.stop =
      make(QStringLiteral("stop"), QStringLiteral("■ Stop"), QKeySequence(Qt::SHIFT | Qt::Key_F5),
           QStringLiteral("End the run: the object is held, the task stops, the "
                          "recording is completed"));
  a.hold = make(QStringLiteral("hold"), QStringLiteral("❚❚ Hold"), QKeySequence(Qt::Key_F6),
                QStringLiteral("Hold: stop the arm and the state machine; the grip keeps "
                               "the object, slip avoidance on (again to resume)"));
  a.estop = make(QStringLiteral("estop"), QStringLiteral("E-STOP"), QKeySequence(Qt::Key_F12),
                 QStringLiteral("Emergency stop: arm stopped, grip kept with slip "
                                "avoidance on, nothing resumes until Stop"));
  a.estop->setShortcutContext(Qt::ApplicationShortcut);
  a.record =
      make(QStringLiteral("record"), QStringLiteral("● Record"), QKeySequence(Qt::CTRL | Qt::Key_R),
           QStringLiteral("Record the next run (CSV + JSON sidecar)"));
  a.record->setCheckable(true);
  a.pauseView =
      make(QStringLiteral("pauseView"), QStringLiteral("Pause view"), QKeySequence(Qt::Key_F8),
           QStringLiteral("Freeze the plots (the run goes on); zoom, pan and the "
                          "cursor work while paused"));
  a.pauseView->setCheckable(true);
  a.exportPlots =
      make(QStringLiteral("export"), QStringLiteral("Export plots…"),
           QKeySequence(Qt::CTRL | Qt::Key_E), QStringLiteral("Save the plots as PNG, PDF or SVG"));
  a.openScenario = make(QStringLiteral("openScenario"), QStringLiteral("Open scenario…"),
                        QKeySequence(Qt::CTRL | Qt::Key_O), QStringLiteral("Run a scenario file"));
  a.quit = make(QStringLiteral("quit"), QStringLiteral("Quit"), QKeySequence(Qt::CTRL | Qt::Key_Q),
                QStringLiteral("Quit (a running task is held, stopped and its recording "
                               "completed)"));

  connect(a.start, &QAction::triggered, this, [this] { startRun(); });
  connect(a.stop, &QAction::triggered, this, &RunControl::stopRun);
  connect(a.hold, &QAction::triggered, this, &RunControl::toggleHold);
  connect(a.estop, &QAction::triggered, this, &RunControl::emergencyStop);
  connect(a.record, &QAction::toggled, this, &RunControl::setRecording);
  connect(a.pauseView, &QAction::toggled, this, &RunControl::setViewPaused);
  connect(a.exportPlots, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        &parts_.window, QStringLiteral("Export plots"), QStringLiteral("handover-plots.png"),
        QStringLiteral("PNG image (*.png);;PDF document (*.pdf);;SVG drawing (*.svg)"));
    if (!path.isEmpty()) exportPlots(path);
  });
  connect(a.openScenario, &QAction::triggered, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(&parts_.window, QStringLiteral("Open scenario"),
                                     parts_.options.resources + QStringLiteral("/scenarios"),
                                     QStringLiteral("Scenarios (*.json)"));
    if (!path.isEmpty()) parts_.scenarios->openScenarioFile(path);
  });
  connect(a.quit, &QAction::triggered, &parts_.window, &QWidget::close);
}

void RunControl::buildToolBar(QToolBar& bar) {
  bar.addSeparator();
  bar.addAction(actions_.start);
  bar.addAction(actions_.stop);
  bar.addAction(actions_.hold);
  estopButton_ = new QToolButton(&bar);
  estopButton_->setDefaultAction(actions_.estop);
  estopButton_->setObjectName(QStringLiteral("estopButton"));
  estopButton_->setStyleSheet(QStringLiteral(
      "QToolButton { background: #c8102e; color: white; font-weight: bold; padding: 4px 10px;"
      " border: 2px solid #7a0a1c; border-radius: 4px; }"
      "QToolButton:disabled { background: #e7b3bb; color: #f8e8ea; border-color: #d9a0a9; }"
      "QToolButton:pressed { background: #8f0b21; }"));
  bar.addWidget(estopButton_);
  bar.addAction(actions_.record);
  speedBox_ = new QComboBox(&bar);
  speedBox_->setObjectName(QStringLiteral("speed"));
  for (const app::RunSpeed speed : kChoosableRunSpeeds) speedBox_->addItem(runSpeedLabel(speed));
  speedBox_->setToolTip(QStringLiteral(
      "Real time: the worker at its 500 Hz deadlines, the camera in its own thread. 2×, 5× and "
      "as fast as possible tick in lockstep (the camera between ticks, reproducible per seed); "
      "the plots still redraw at 60 Hz. Lockstep speeds can change during a run."));
  connect(speedBox_, qOverload<int>(&QComboBox::activated), this,
          [this](int index) { setSpeed(kChoosableRunSpeeds[index]); });
  bar.addWidget(new QLabel(QStringLiteral("  Speed "), &bar));
  bar.addWidget(speedBox_);

  bar.addSeparator();
  TimePlots* plots = parts_.plots;
  windowBox_ = new QDoubleSpinBox(&bar);
  windowBox_->setObjectName(QStringLiteral("window"));
  windowBox_->setRange(TimePlots::kMinWindow, TimePlots::kMaxWindow);
  windowBox_->setDecimals(0);
  windowBox_->setSuffix(QStringLiteral(" s"));
  windowBox_->setValue(plots->window());
  windowBox_->setToolTip(QStringLiteral("Length of the plots' time window (2–60 s)"));
  connect(windowBox_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [plots](double seconds) { plots->setWindow(seconds); });
  bar.addWidget(new QLabel(QStringLiteral(" Window "), &bar));
  bar.addWidget(windowBox_);
  bar.addAction(actions_.pauseView);
}

void RunControl::connectRunAndViews() {
  TimePlots* plots = parts_.plots;
  CursorReadout* cursor = parts_.cursor;
  connect(&parts_.controller, &RunController::stateChanged, this, &RunControl::updateRunControls);
  connect(&parts_.controller, &RunController::message, this,
          [this](const QString& text) { parts_.status->showBanner(text, true); });
  connect(&parts_.parameters, &ParameterSet::changed, this,
          [this, plots] { plots->setParameters(parts_.parameters.values()); });
  connect(plots, &TimePlots::followingChanged, this, [this, plots, cursor](bool following) {
    actions_.pauseView->setChecked(!following);
    cursor->showAt(plots->cursorTime());
  });
  connect(plots, &TimePlots::cursorMoved, this,
          [cursor](double t) { cursor->showAt(std::optional<double>(t)); });
  connect(parts_.eventView, &EventLogView::entryActivated, this, [this, plots](double t) {
    setViewPaused(true);
    plots->centreOn(t);
    plots->setCursorTime(t);
  });
}

void RunControl::startFrames() {
  frameTimer_.setInterval(kFrameIntervalMs);
  connect(&frameTimer_, &QTimer::timeout, this, &RunControl::frame);
  frameTimer_.start();
}

void RunControl::stopFrames() {
  frameTimer_.stop();
}

int RunControl::speedIndex() const {
  return runSpeedIndex(speed_);
}

void RunControl::restoreSpeed(int index) {
  if (index >= 0 && index < 4) speed_ = kChoosableRunSpeeds[index];
  parts_.controller.setSpeed(speed_);
}

void RunControl::resetRunViews(int robots,
                               const std::vector<std::vector<app::MachineKind>>& machines,
                               const QStringList& titles) {
  parts_.store.reset(robots);
  parts_.log.clear();
  parts_.plots->configure(machines, titles);
  parts_.plots->setParameters(parts_.parameters.values());
  parts_.recordings->forgetOverlay();
  parts_.limitSurface->configure(robots, std::make_shared<const core::LimitSurfaceCurves>(
                                             parts_.parameters.values().pressureExponent));
  parts_.cursor->configure(robots);
}

QString RunControl::recordPathFor(const QString& label) const {
  const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
  return QDir(parts_.settings->recordFolder())
      .filePath(QStringLiteral("%1_%2.csv").arg(label, stamp));
}

bool RunControl::prepareRecording(const QString& label, QString& path) {
  const QString folder = parts_.settings->recordFolder();
  if (!QDir().mkpath(folder)) {
    parts_.status->showBanner(QStringLiteral("recording folder %1 cannot be created; choose "
                                             "another with File ▸ Recording folder")
                                  .arg(folder),
                              true);
    return false;
  }
  path = recordPathFor(label);
  return true;
}

bool RunControl::startRun() {
  RunController& controller = parts_.controller;
  if (controller.running() || controller.connecting()) return false;
  if (parts_.hardware->chosen()) return parts_.hardware->startHardwareRun();
  ScenarioChoice& scenarios = *parts_.scenarios;
  drivers::sim::ScenarioSpec spec;
  try {
    spec =
        app::loadScenario(scenarios.selection().json, scenarios.selection().origin, parts_.objects);
  } catch (const std::exception& error) {
    parts_.status->showBanner(QString::fromUtf8(error.what()), true);
    return false;
  }
  app::LiveRunOptions options;
  options.speed = speed_;
  options.scenarioFile = scenarios.selection().file.isEmpty() ? scenarios.selection().origin
                                                              : scenarios.selection().file;
  options.targetDirectory = parts_.options.targetDirectory.toStdString();
  options.realtimePriority = parts_.options.realtimePriority;
  if (recording_ && !prepareRecording(scenarios.selection().label, options.recordPath)) {
    return false;
  }
  scenarios.applySelection(scenarios.selection());  // fresh columns, store and log for this run
  if (const std::optional<QString> refusal =
          controller.start(spec, scenarios.selection().label, options)) {
    parts_.status->showBanner(*refusal, true);
    return false;
  }
  seenCameraSequence_ = 0;
  setViewPaused(false);
  return true;
}

void RunControl::stopRun() {
  parts_.controller.stop();
}

void RunControl::toggleHold() {
  RunController& controller = parts_.controller;
  if (!controller.running() || controller.emergencyStopped()) return;
  if (controller.holdRequested()) {
    controller.resume();
  } else {
    controller.hold();
  }
}

void RunControl::emergencyStop() {
  parts_.controller.emergencyStop();
}

void RunControl::setSpeed(app::RunSpeed speed) {
  RunController& controller = parts_.controller;
  if (controller.running() && !controller.setSpeed(speed)) {
    parts_.status->showBanner(
        QStringLiteral("A real-time run keeps its speed; the speed between real time and "
                       "lockstep changes at the next Start"),
        false);
  } else {
    speed_ = speed;
    if (!controller.running()) controller.setSpeed(speed);
  }
  updateRunControls();
}

void RunControl::setRecording(bool on) {
  recording_ = on;
  if (actions_.record->isChecked() != on) actions_.record->setChecked(on);
}

void RunControl::setViewPaused(bool paused) {
  parts_.plots->setFollowing(!paused);
  if (actions_.pauseView->isChecked() != paused) actions_.pauseView->setChecked(paused);
  if (!paused) parts_.cursor->showAt(std::nullopt);
}

bool RunControl::exportPlots(const QString& path) {
  QString error;
  if (!parts_.plots->exportTo(path, &error)) {
    parts_.status->showBanner(error, true);
    return false;
  }
  parts_.status->showBanner(QStringLiteral("plots exported to %1").arg(path), false);
  return true;
}

void RunControl::updateRunControls() {
  const RunController& controller = parts_.controller;
  const bool connecting = controller.connecting();
  const bool running = controller.running();
  const bool estopped = controller.emergencyStopped();
  const bool hardware = parts_.hardware->chosen();
  actions_.start->setEnabled(!running && !connecting);
  actions_.stop->setEnabled(running || connecting);
  actions_.hold->setEnabled(running && !estopped);
  actions_.hold->setText(controller.holdRequested() ? QStringLiteral("▶ Resume")
                                                    : QStringLiteral("❚❚ Hold"));
  actions_.estop->setEnabled(running);
  actions_.record->setEnabled(!running && !connecting);
  actions_.record->setToolTip(running ? QStringLiteral("Record applies to the next run")
                                      : QStringLiteral("Record the next run (CSV + JSON sidecar) "
                                                       "into %1 (Ctrl+R)")
                                            .arg(parts_.settings->recordFolder()));
  parts_.scenarios->showRunState(running, connecting);
  parts_.hardware->showRunState(running, connecting);
  speedBox_->setCurrentIndex(runSpeedIndex(controller.running() ? controller.speed() : speed_));
  // While a run goes, only the lockstep speeds can change (among themselves).
  const bool realTimeRun = running && controller.speed() == app::RunSpeed::RealTime;
  for (int i = 0; i < speedBox_->count(); ++i) {
    const bool realTimeItem = kChoosableRunSpeeds[i] == app::RunSpeed::RealTime;
    const bool enabled = !running || (!realTimeRun && !realTimeItem);
    setComboItemEnabled(speedBox_, i, enabled,
                        enabled ? QString()
                                : QStringLiteral("changes between real time and lockstep at the "
                                                 "next Start"));
  }
  // A rig runs on the devices' clock: real time only.
  speedBox_->setEnabled(!realTimeRun && !hardware && !connecting);
  if (hardware) speedBox_->setCurrentIndex(0);
  parts_.status->updateStatus();
}

void RunControl::frame() {
  RunController& controller = parts_.controller;
  ++frameCount_;
  if (controller.running()) controller.drain();
  parts_.recordings->advancePlayback();
  parts_.plots->refresh();
  if (parts_.limitSurface->isVisible()) parts_.limitSurface->refresh();
  if (const app::CameraSnapshot* snapshot = controller.cameraSnapshot()) {
    if (snapshot->sequence != 0 && snapshot->sequence != seenCameraSequence_) {
      seenCameraSequence_ = snapshot->sequence;
      parts_.camera->setSnapshot(*snapshot);
    }
  }
  if (frameCount_ % 6 == 0) {
    parts_.camera->setTaskTime(parts_.store.latestTime());
    parts_.status->updateStatus();
    if (parts_.plots->following() && parts_.cursor->isVisible()) {
      parts_.cursor->showAt(std::nullopt);
    }
  }
  if (frameCount_ % 15 == 0) parts_.status->updateLoopHealth(seenCameraSequence_ > 0);
}

}  // namespace handover::ui
