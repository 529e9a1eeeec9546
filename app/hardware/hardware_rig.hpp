// The hardware rig as a world backend: the devices a hardware profile names (WSG grippers through
// drivers/wsg, SUNTouch fingertips through drivers/suntouch, the eye-in-hand RGB-D camera of a
// robot that servos through drivers/camera with its own vision thread, a simulated arm until an
// arm driver exists) behind the ports, one RobotController per robot on them — the class the
// simulated world runs — ticked in real time by the worker. It has no truth: telemetry holds what
// the controller measured and decided. Devices are started and checked by name (connect()) before a
// task runs.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "app/control/robot_controller.hpp"
#include "app/hardware/hardware_profile.hpp"
#include "app/recording/camera_frame_recorder.hpp"
#include "app/recording/recording_format.hpp"
#include "app/runtime/tick_task.hpp"
#include "app/vision/port_vision_thread.hpp"
#include "drivers/sim/scenario_spec.hpp"
#include "drivers/suntouch/suntouch_fingertips.hpp"
#include "drivers/virtual_arm/virtual_arm.hpp"
#include "drivers/wsg/wsg_gripper.hpp"

namespace handover::app {

// The controller configuration of robot `robot` on the rig: its machine, the Table 1 friction,
// the device limit, the object width and initial grip of the profile (also what a recording's
// sidecar keeps of it); the fingertips' silence limit in ticks of a loop at `loopRate` Hz.
RobotControllerConfig rigControllerConfig(const HardwareProfile& profile, int robot,
                                          double loopRate);

// The profile's task as the run metrics and the window know it ("r2h" → R2H, …).
drivers::sim::TaskKind rigTaskKind(const HardwareProfile& profile);
// What a recording's sidecar keeps of a rig run: the profile, each robot's controller
// configuration and the parameters (a replay configures the same controller from it).
RunMetadata rigRecordingMetadata(const HardwareProfile& profile,
                                 const core::ControlParameters& parameters);

class HardwareRigTask : public TickTask {
 public:
  // Loads the calibration files (ConfigError naming a file that does not load); starts nothing.
  HardwareRigTask(const HardwareProfile& profile, const core::ControlParameters& parameters,
                  std::shared_ptr<const core::LimitSurfaceCurves> curves = nullptr);
  ~HardwareRigTask() override;

  // Starts every device's driver and waits up to `timeout` s for each to answer (gripper: its
  // first fast-mode exchange; fingertips: a frame with the bias taken; a camera: opened, its
  // images the target's size). One line per device that did not, naming the robot, the device
  // and why; empty when all answered.
  // `cancel` (optional): set by another thread, ends the wait at once (no problems reported for
  // what had not answered yet; the caller knows it cancelled).
  std::vector<std::string> connect(double timeout, const std::atomic<bool>* cancel = nullptr);
  // Stops every device's thread and closes it (the camera released, its recorded frames written
  // to the end); the counters stay for deviceReport(). The end of a run; idempotent.
  void stopDevices();
  // Records robots[0]'s camera frames into `folder` (recording/camera_frame_recorder.hpp) from
  // the run's start; call before connect(). Throws std::runtime_error naming the folder when it
  // cannot be written. Nothing without a camera.
  void recordCameraFrames(const std::string& folder);
  // One line per device with its state, for the operator ("robot 0 gripper WSG-50 at …: ok").
  std::vector<std::string> deviceReport() const;

  void tick(const TickContext& context, TelemetryRecord& record) noexcept override;
  void adopt(const core::ControlParameters& parameters, std::uint32_t version) noexcept override;
  void command(const WorkerCommand& command) noexcept override;
  bool finished() const noexcept override;
  double time() const noexcept override { return time_; }

  int robotCount() const { return static_cast<int>(robots_.size()); }
  const RobotController& controller(int robot) const { return *robots_[robot].controller; }

 private:
  struct Robot {
    std::string gripperName;
    std::string gripperAddress;
    std::array<std::string, 2> fingertipNames;
    long biasFrames = 0;  // frames a fingertip reads before its bias is taken (discard + average)
    std::unique_ptr<drivers::wsg::WsgGripper> gripper;
    std::unique_ptr<drivers::suntouch::SunTouchFingertips> fingertips;
    std::unique_ptr<drivers::VirtualArm> arm;
    std::unique_ptr<RobotController> controller;
    // robots[0]'s eye-in-hand camera when it servos (H2R, R2R receiver): opened by connect().
    std::string cameraName;
    HardwareCameraProfile camera;
    core::TargetImage target;
    Eigen::Isometry3d gripperFromCamera = Eigen::Isometry3d::Identity();
    std::unique_ptr<CameraFrameRecorder> frames;  // before vision: destroyed after it
    std::unique_ptr<PortVisionThread> vision;
    std::uint32_t visionStaleTicks = 0;
  };
  std::string openCamera(Robot& robot);

  HardwareProfile profile_;
  std::vector<Robot> robots_;
  std::uint32_t parameterVersion_ = 0;
  OperatorState operatorState_;
  bool started_ = false;
  bool visionOriginSet_ = false;
  core::VisionPipelineConfig cameraPipeline_;
  std::chrono::steady_clock::time_point start_;
  double time_ = 0.0;
};

}  // namespace handover::app
