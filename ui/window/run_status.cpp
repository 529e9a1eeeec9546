// The banner, the status bar and the loop health of the run (run_status.hpp).
#include "ui/window/run_status.hpp"

#include <QLabel>
#include <QStatusBar>
#include <QVBoxLayout>

#include "ui/main_window.hpp"
#include "ui/model/parameter_set.hpp"
#include "ui/model/run_controller.hpp"
#include "ui/model/signal_catalog.hpp"
#include "ui/model/signal_store.hpp"
#include "ui/panels/loop_health_panel.hpp"
#include "ui/panels/parameter_panel.hpp"
#include "ui/window/window_parts.hpp"

namespace handover::ui {

void RunStatus::buildBanner(QWidget* central, QVBoxLayout* layout) {
  banner_ = new QLabel(central);
  banner_->setWordWrap(true);
  banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  banner_->setVisible(false);
  banner_->setMargin(6);
  layout->addWidget(banner_);
}

void RunStatus::buildStatusBar() {
  MainWindow& window = parts_.window;
  statusTime_ = new QLabel(&window);
  statusFactor_ = new QLabel(&window);
  statusRobots_ = new QLabel(&window);
  statusHold_ = new QLabel(&window);
  statusVersion_ = new QLabel(&window);
  statusTime_->setToolTip(QStringLiteral("the task's clock (simulated time)"));
  statusFactor_->setToolTip(QStringLiteral("real-time factor: task seconds per wall second"));
  statusRobots_->setToolTip(QStringLiteral("each robot's state machine and state"));
  statusHold_->setToolTip(
      QStringLiteral("why a robot holds the object safely (arm stopped, state machine frozen) and "
                     "what the grip does: slip avoidance stays on while the fingertips are "
                     "trusted, the reference freezes when they are not"));
  statusVersion_->setToolTip(QStringLiteral("the parameter version the worker runs with"));
  window.statusBar()->addWidget(statusTime_);
  window.statusBar()->addWidget(statusFactor_);
  window.statusBar()->addWidget(statusRobots_, 1);
  window.statusBar()->addPermanentWidget(statusHold_);
  window.statusBar()->addPermanentWidget(statusVersion_);
}

void RunStatus::showBanner(const QString& text, bool error) {
  banner_->setStyleSheet(error ? QStringLiteral("background: #fbe3e4; color: #7a1010; border: 1px "
                                                "solid #e0a0a0;")
                               : QStringLiteral("background: #e6f2e6; color: #1d4d1d; border: 1px "
                                                "solid #a8cca8;"));
  banner_->setText(text);
  banner_->setVisible(!text.isEmpty());
}

QString RunStatus::bannerText() const {
  return banner_->isVisible() ? banner_->text() : QString();
}

void RunStatus::updateStatus() {
  const SignalStore& store = parts_.store;
  const RunController& controller = parts_.controller;
  const app::TelemetryRecord& latest = store.latest();
  statusTime_->setText(QStringLiteral("t = %1 s").arg(controller.simulatedTime(), 0, 'f', 3));
  statusFactor_->setText(controller.running()
                             ? QStringLiteral("×%1 (%2)")
                                   .arg(controller.realTimeFactor(), 0, 'f', 2)
                                   .arg(QString::fromUtf8(app::runSpeedName(controller.speed())))
                             : QStringLiteral("stopped"));
  QStringList robots;
  QStringList holds;
  for (int r = 0; r < store.robotCount(); ++r) {
    const app::RobotTelemetry& robot = latest.robots[r];
    const auto machine = static_cast<app::MachineKind>(robot.machine);
    robots << QStringLiteral("robot %1: %2 · %3")
                  .arg(r)
                  .arg(QString::fromUtf8(app::machineKindName(machine)),
                       QString::fromUtf8(machineStateName(machine, robot.fsmState)));
    if (robot.holdReason != 0) {
      QString hold = QStringLiteral("robot %1 %2")
                         .arg(r)
                         .arg(QString::fromUtf8(
                             app::holdReasonName(static_cast<app::HoldReason>(robot.holdReason))));
      hold += app::holdTrustsFingertips(static_cast<app::HoldReason>(robot.holdReason))
                  ? QStringLiteral(": slip avoidance on")
                  : QStringLiteral(": grip frozen");
      if (robot.holdReason == static_cast<std::uint8_t>(app::HoldReason::ForceNoise)) {
        // docs/method.md §6 live: which force the measured noise hides.
        hold += QStringLiteral(" (σ_g %1 N hides %2)")
                    .arg(robot.guardNoise, 0, 'f', 2)
                    .arg(robot.noiseRefusal ==
                                 static_cast<std::uint8_t>(app::NoiseRefusal::PullThreshold)
                             ? QStringLiteral("ψ_p")
                             : QStringLiteral("(ν_w − ν_s)·|f_z,i^w|"));
      }
      holds << hold;
    }
  }
  statusRobots_->setText(store.empty() ? QStringLiteral("ready: press Start (F5)")
                                       : robots.join(QStringLiteral("   ")));
  statusHold_->setText(holds.isEmpty()
                           ? QStringLiteral("hold: none")
                           : QStringLiteral("HOLD: ") + holds.join(QStringLiteral(", ")));
  statusHold_->setStyleSheet(
      holds.isEmpty() ? QString() : QStringLiteral("color: #b01c1c; font-weight: bold;"));
  statusVersion_->setText(
      QStringLiteral("parameters v%1").arg(controller.workerParameterVersion()));
  parts_.parameterPanel->setVersions(controller.publishedParameterVersion(),
                                     controller.workerParameterVersion(), controller.running());
}

QString RunStatus::statusText() const {
  return QStringList{statusTime_->text(), statusFactor_->text(), statusRobots_->text(),
                     statusHold_->text(), statusVersion_->text()}
      .join(QStringLiteral(" | "));
}

void RunStatus::updateLoopHealth(bool cameraSeen) {
  RunController& controller = parts_.controller;
  LoopHealth health;
  health.running = controller.running();
  health.statistics = controller.statistics();
  const app::LiveRun* run = controller.run();
  const double rate = parts_.parameters.values().loopRate;
  health.mode = controller.speed() == app::RunSpeed::RealTime
                    ? QStringLiteral("real time at %1 Hz").arg(rate)
                    : QStringLiteral("lockstep at %1 Hz ticks, %2")
                          .arg(rate)
                          .arg(QString::fromUtf8(app::runSpeedName(controller.speed())));
  health.realTimeFactor = controller.realTimeFactor();
  health.hasCamera = controller.cameraFrameRate() > 0.0 || cameraSeen;
  health.cameraFrameRate = controller.cameraFrameRate();
  health.cameraLatency = controller.cameraLatency();
  health.staleVisionTicks = parts_.store.latest().robots[0].visionStaleTicks;
  if (run != nullptr) {
    health.realtimeMessage = QString::fromStdString(run->realtimeReport().message);
    health.recorderDropped = run->recordedRowsDropped();
  }
  parts_.loopHealth->show(health);
}

}  // namespace handover::ui
