// Choosing a hardware profile, showing its rig and starting it (hardware_workflow.hpp).
#include "ui/window/hardware_workflow.hpp"

#include <QAction>
#include <QLabel>
#include <QStringList>
#include <QToolBar>
#include <algorithm>

#include "ui/main_window.hpp"
#include "ui/model/recording_session.hpp"
#include "ui/model/run_controller.hpp"
#include "ui/model/signal_catalog.hpp"
#include "ui/panels/camera_view.hpp"
#include "ui/window/recordings_workflow.hpp"
#include "ui/window/run_control.hpp"
#include "ui/window/run_status.hpp"
#include "ui/window/scenario_choice.hpp"
#include "ui/window/window_parts.hpp"
#include "ui/window/window_widgets.hpp"

namespace handover::ui {

void HardwareWorkflow::buildProfileLabel(QToolBar& bar) {
  profileLabel_ = new QLabel(&bar);
  profileLabel_->setObjectName(QStringLiteral("profileLabel"));
  profileAction_ = bar.addWidget(profileLabel_);
  profileAction_->setVisible(false);
}

bool HardwareWorkflow::openHardwareProfile(const QString& path) {
  if (parts_.controller.running() || parts_.controller.connecting()) {
    parts_.status->showBanner(
        QStringLiteral("Stop the run before choosing a hardware profile (%1)").arg(path), true);
    return false;
  }
  app::HardwareProfile profile;
  try {
    profile = app::loadHardwareProfile(path);
  } catch (const std::exception& error) {
    parts_.status->showBanner(QString::fromUtf8(error.what()), true);
    parts_.scenarios->showCurrentSource();
    return false;
  }
  if (parts_.session.isOpen()) parts_.recordings->closeRecording();
  hardware_ = std::move(profile);
  showHardwareProfile();
  parts_.run->updateRunControls();
  return true;
}

void HardwareWorkflow::closeHardwareProfile() {
  if (!hardware_ || parts_.controller.running() || parts_.controller.connecting()) return;
  hardware_.reset();
  parts_.scenarios->applySelection(parts_.scenarios->selection());  // the one chosen before
  parts_.run->updateRunControls();
}

void HardwareWorkflow::showHardwareProfile() {
  const app::HardwareProfile& profile = *hardware_;
  const QString name = QString::fromStdString(profile.name);
  parts_.window.setWindowTitle(QStringLiteral("Handover Studio — %1 (hardware)").arg(name));
  const int robots = std::min<int>(static_cast<int>(profile.robots.size()), app::kMaxRobots);
  const auto machines = machinesOfTask(profile.task, robots);
  QStringList titles, devices;
  for (int r = 0; r < robots; ++r) {
    const app::HardwareRobotProfile& robot = profile.robots[static_cast<std::size_t>(r)];
    QStringList roles;
    for (const app::MachineKind m : machines[static_cast<std::size_t>(r)]) {
      roles << machineRoleLabel(m);
    }
    titles << QStringLiteral("robot %1 — %2, %3")
                  .arg(r)
                  .arg(QString::fromStdString(robot.robot), roles.join(QStringLiteral(", then ")));
    const QString camera =
        robot.camera.kind == "none"
            ? QString()
            : QStringLiteral(", camera %1")
                  .arg(QString::fromStdString(robot.camera.kind == "uvc" ? robot.camera.colorDevice
                                                                         : robot.camera.folder));
    devices << QStringLiteral("%1: %2 at %3:%4, fingertips on %5 and %6%8, %7 arm")
                   .arg(QString::fromStdString(robot.robot),
                        QString::fromStdString(robot.gripper.model),
                        QString::fromStdString(robot.gripper.address))
                   .arg(robot.gripper.port)
                   .arg(QString::fromStdString(robot.fingertips.devices[0]),
                        QString::fromStdString(robot.fingertips.devices[1]),
                        QString::fromStdString(robot.arm.kind), camera);
  }
  parts_.run->resetRunViews(robots, machines, titles);
  const app::HardwareCameraProfile& rigCamera = profile.robots.front().camera;
  parts_.camera->setNoCamera(
      rigCamera.kind == "none"
          ? QStringLiteral("No camera on this rig (its profile's camera is \"none\")")
          : QStringLiteral("The rig's camera (%1) feeds the servo; its images are not shown in "
                           "this view yet — the servo error plot shows what it does")
                .arg(QString::fromStdString(rigCamera.kind == "uvc" ? rigCamera.colorDevice
                                                                    : rigCamera.folder)));
  parts_.status->showBanner(
      QStringLiteral(
          "Hardware profile %1 (%2): %3. Start connects every device (up to "
          "%4 s in all) and runs in real time; Source ▸ Simulated goes back to the scenarios.")
          .arg(name, taskLabel(profile.task), devices.join(QStringLiteral("; ")))
          .arg(parts_.options.connectTimeout, 0, 'g', 3),
      false);
}

bool HardwareWorkflow::startHardwareRun() {
  app::LiveRunOptions options;
  options.speed = app::RunSpeed::RealTime;
  options.scenarioFile = hardware_->file;
  options.realtimePriority = parts_.options.realtimePriority;
  const QString label = QString::fromStdString(hardware_->name);
  if (parts_.run->recording() && !parts_.run->prepareRecording(label, options.recordPath)) {
    return false;
  }
  showHardwareProfile();  // fresh columns, store and log for this run
  if (const std::optional<QString> refusal = parts_.controller.startHardware(
          *hardware_, label, options, parts_.options.connectTimeout)) {
    parts_.status->showBanner(*refusal, true);
    return false;
  }
  parts_.status->showBanner(QStringLiteral("Connecting to the devices of %1 …").arg(label), false);
  connectingBanner_ = true;
  parts_.run->setViewPaused(false);
  return true;
}

void HardwareWorkflow::showRunState(bool running, bool connecting) {
  profileAction_->setVisible(hardware_.has_value());
  if (hardware_) {
    profileLabel_->setText(QStringLiteral("  Profile <b>%1</b> (%2) ")
                               .arg(QString::fromStdString(hardware_->name).toHtmlEscaped(),
                                    taskLabel(hardware_->task)));
    profileLabel_->setToolTip(hardware_->file);
  }
  if (connectingBanner_ && !connecting) {
    connectingBanner_ = false;  // connected (the log lists the devices) or refused (message)
    if (running) parts_.status->showBanner(QString(), false);
  }
}

}  // namespace handover::ui
