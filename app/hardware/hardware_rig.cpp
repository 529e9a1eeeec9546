// The hardware rig backend (hardware_rig.hpp).
#include "app/hardware/hardware_rig.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "app/vision/camera_mount.hpp"
#include "app/vision/camera_servo.hpp"
#include "drivers/camera/frame_folder.hpp"
#include "drivers/camera/image_conversion.hpp"
#include "drivers/camera/uvc_rgbd_camera.hpp"

namespace handover::app {
namespace {

MachineKind machineFor(const std::string& task, int robot) {
  if (task == "r2h") return robot == 0 ? MachineKind::R2H : MachineKind::None;
  if (task == "h2r") return robot == 0 ? MachineKind::H2R : MachineKind::None;
  if (task == "r2r") return robot == 0 ? MachineKind::R2RReceiver : MachineKind::R2RGiver;
  return MachineKind::None;
}

}  // namespace

RobotControllerConfig rigControllerConfig(const HardwareProfile& profile, int index,
                                          double loopRate) {
  const HardwareRobotProfile& spec = profile.robots[static_cast<std::size_t>(index)];
  RobotControllerConfig config;
  config.machine = machineFor(profile.task, index);
  config.mu = spec.mu;
  config.delta = spec.delta;
  config.viscousPerArea = spec.viscousPerArea;
  config.sigma1 = spec.sigma1;
  config.objectWidth = spec.objectWidth;
  config.gripperMaxForce = spec.gripper.limits.maxForce;
  config.sampleLimits = drivers::sampleLimitsForGripper(spec.gripper.limits.maxForce);
  if (spec.fingertips.forceRange > 0.0)
    config.sampleLimits.fingertipForce = spec.fingertips.forceRange;
  if (spec.fingertips.torqueRange > 0.0) {
    config.sampleLimits.fingertipTorque = spec.fingertips.torqueRange;
  }
  config.initialGrip = spec.initialGrip;
  config.staleTicks =
      std::max(1, static_cast<int>(std::lround(spec.fingertips.silenceLimit * loopRate)));
  return config;
}

drivers::sim::TaskKind rigTaskKind(const HardwareProfile& profile) {
  if (profile.task == "h2r") return drivers::sim::TaskKind::H2R;
  if (profile.task == "r2r") return drivers::sim::TaskKind::R2R;
  return drivers::sim::TaskKind::R2H;
}

RunMetadata rigRecordingMetadata(const HardwareProfile& profile,
                                 const core::ControlParameters& parameters) {
  RunMetadata m;
  m.scenarioName = profile.name;
  m.scenarioFile = profile.file.toStdString();
  m.task = profile.task;
  m.object = "";
  m.robotCount = static_cast<int>(profile.robots.size());
  m.period = 1.0 / parameters.loopRate;
  m.parameters = parameters;
  for (std::size_t i = 0; i < profile.robots.size(); ++i) {
    const HardwareRobotProfile& spec = profile.robots[i];
    RobotRunInfo robot;
    const RobotControllerConfig config =
        rigControllerConfig(profile, static_cast<int>(i), parameters.loopRate);
    robot.machines = {machineKindName(config.machine)};
    robot.robot = spec.robot;
    robot.mu = config.mu;
    robot.delta = config.delta;
    robot.viscousPerArea = config.viscousPerArea;
    robot.sigma1 = config.sigma1;
    robot.fingerOffset = config.objectWidth;
    robot.initialGripReference = config.initialGrip;
    robot.gripperMaxForce = config.gripperMaxForce;
    robot.fingertipForceRange = config.sampleLimits.fingertipForce;
    robot.fingertipTorqueRange = config.sampleLimits.fingertipTorque;
    m.robots.push_back(robot);
  }
  return m;
}

HardwareRigTask::HardwareRigTask(const HardwareProfile& profile,
                                 const core::ControlParameters& parameters,
                                 std::shared_ptr<const core::LimitSurfaceCurves> curves)
    : profile_(profile) {
  robots_.resize(profile.robots.size());
  for (std::size_t i = 0; i < profile.robots.size(); ++i) {
    const HardwareRobotProfile& spec = profile.robots[i];
    Robot& robot = robots_[i];
    const int index = static_cast<int>(i);
    robot.gripperName = "robot " + std::to_string(index) + " gripper " + spec.gripper.model;
    robot.gripperAddress = spec.gripper.address + ":" + std::to_string(spec.gripper.port);
    drivers::wsg::WsgGripperOptions gripper;
    gripper.connection.host = spec.gripper.address;
    gripper.connection.port = static_cast<std::uint16_t>(spec.gripper.port);
    gripper.limits = spec.gripper.limits;
    gripper.forceGain = spec.gripper.forceGain;
    robot.gripper = std::make_unique<drivers::wsg::WsgGripper>(gripper);

    std::array<drivers::suntouch::FingertipCalibration, 2> calibrations;
    drivers::suntouch::SunTouchOptions fingertips;
    for (int k = 0; k < 2; ++k) {
      const auto f = static_cast<std::size_t>(k);
      robot.fingertipNames[f] = "robot " + std::to_string(index) + " fingertip " +
                                std::to_string(k) + " on " + spec.fingertips.devices[f];
      try {
        calibrations[f] =
            drivers::suntouch::FingertipCalibration::load(spec.fingertips.calibrations[f]);
      } catch (const std::runtime_error& error) {
        throw ConfigError(profile.file.toStdString() + ": robots[" + std::to_string(index) +
                          "].fingertips.calibrations[" + std::to_string(k) + "]: " + error.what());
      }
      fingertips.devices[f] = spec.fingertips.devices[f];
    }
    robot.biasFrames = fingertips.conditioning.biasDiscard + fingertips.conditioning.biasAverage;
    robot.fingertips =
        std::make_unique<drivers::suntouch::SunTouchFingertips>(fingertips, calibrations);

    core::PlanarPose start;
    start.position = core::Vector2(spec.arm.position[0], spec.arm.position[1]);
    start.angle = spec.arm.angle;
    robot.arm = std::make_unique<drivers::VirtualArm>(drivers::VirtualArmParameters{}, start);

    robot.controller = std::make_unique<RobotController>(
        index, curves, parameters, rigControllerConfig(profile, index, parameters.loopRate),
        *robot.fingertips, *robot.gripper, *robot.arm);

    robot.camera = spec.camera;
    if (spec.camera.kind != "none") {
      robot.cameraName =
          "robot " + std::to_string(index) + " camera " +
          (spec.camera.kind == "uvc" ? spec.camera.colorDevice : "folder " + spec.camera.folder);
      try {
        robot.target = core::loadTargetImage(spec.camera.target);
      } catch (const std::exception& error) {
        throw ConfigError(profile.file.toStdString() + ": robots[" + std::to_string(index) +
                          "].camera.target: " + error.what());
      }
      robot.gripperFromCamera = gripperFromCamera();
      cameraPipeline_ = cameraServoPipelineConfig(parameters, robot.gripperFromCamera);
    }
  }
}

std::string HardwareRigTask::openCamera(Robot& robot) {
  std::unique_ptr<drivers::RgbdCameraPort> port;
  drivers::camera::PinholeIntrinsics size;
  try {
    if (robot.camera.kind == "uvc") {
      drivers::camera::UvcCameraOptions options;
      options.colorDevice = robot.camera.colorDevice;
      options.depthDevice = robot.camera.depthDevice;
      options.calibration = robot.camera.calibration;
      options.frameRate = robot.camera.frameRate;
      auto uvc = std::make_unique<drivers::camera::UvcRgbdCamera>(options);
      if (const std::string problem = uvc->open(); !problem.empty()) return problem;
      size = uvc->calibration().color;
      port = std::move(uvc);
    } else {
      auto folder =
          std::make_unique<drivers::camera::FolderCamera>(robot.camera.folder, robot.camera.paced);
      if (folder->frameCount() == 0) return robot.camera.folder + ": no frames";
      size = folder->calibration().color;
      port = std::move(folder);
    }
  } catch (const std::exception& error) {
    return error.what();
  }
  // The target must be a view through this camera: its size and intrinsics (the loader names
  // what differs and what was expected).
  core::TargetExpectation expected;
  expected.width = static_cast<unsigned>(size.width);
  expected.height = static_cast<unsigned>(size.height);
  expected.intrinsics = drivers::camera::intrinsicsOf(size);
  try {
    robot.target = core::loadTargetImage(robot.camera.target, expected);
  } catch (const std::exception& error) {
    return std::string("the target does not fit this camera: ") + error.what();
  }
  robot.vision = std::make_unique<PortVisionThread>(std::move(port), robot.target, cameraPipeline_);
  if (robot.frames) {
    CameraFrameRecorder* frames = robot.frames.get();
    robot.vision->setFrameSink([frames](const drivers::RgbdFrame& frame) { frames->offer(frame); });
  }
  robot.vision->start();
  return {};
}

HardwareRigTask::~HardwareRigTask() {
  stopDevices();
}

void HardwareRigTask::stopDevices() {
  for (Robot& robot : robots_) {
    if (robot.vision) robot.vision->stopAndReleaseCamera();
    if (robot.frames) robot.frames->finish();
    robot.gripper->stop();
    robot.fingertips->stop();
  }
}

std::vector<std::string> HardwareRigTask::connect(double timeout, const std::atomic<bool>* cancel) {
  std::vector<std::string> problems;
  for (Robot& robot : robots_) {
    try {
      robot.gripper->start();
      robot.fingertips->start();
    } catch (const std::exception& error) {  // a driver thread that cannot start
      problems.push_back(robot.gripperName + ": " + error.what());
    }
    if (robot.camera.kind != "none" && !robot.vision) {
      std::string problem;
      try {
        problem = openCamera(robot);
      } catch (const std::exception& error) {
        problem = error.what();
      }
      if (!problem.empty()) {
        // The driver's message names the device already ("camera /dev/video4: …").
        const std::string named = "camera " + robot.camera.colorDevice + ": ";
        if (problem.rfind(named, 0) == 0) problem.erase(0, named.size());
        problems.push_back(robot.cameraName + ": " + problem);
      }
    }
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  const auto allAnswered = [this] {
    for (const Robot& robot : robots_) {
      if (robot.gripper->state().status != drivers::DeviceStatus::Ok) return false;
      if (robot.fingertips->latest().status != drivers::DeviceStatus::Ok) return false;
    }
    return true;
  };
  while (!allAnswered() && std::chrono::steady_clock::now() < deadline) {
    if (cancel != nullptr && cancel->load()) return {};
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f s", timeout);
  for (const Robot& robot : robots_) {
    if (robot.gripper->state().status != drivers::DeviceStatus::Ok) {
      const std::string why = robot.gripper->lastError();  // it names the address
      problems.push_back(
          robot.gripperName + ": " +
          (why.empty() ? "WSG at " + robot.gripperAddress + ": no answer within " + seconds : why));
    }
    for (int k = 0; k < 2; ++k) {
      const drivers::suntouch::FingerCounters counters = robot.fingertips->counters(k);
      if (counters.frames >= robot.biasFrames) continue;       // reading, and its bias is taken
      const std::string why = robot.fingertips->lastError(k);  // it names the device
      problems.push_back(robot.fingertipNames[static_cast<std::size_t>(k)] + ": " +
                         (!why.empty()
                              ? why
                              : std::to_string(counters.frames) + " frames within " + seconds +
                                    " (the bias takes " + std::to_string(robot.biasFrames) + ")"));
    }
  }
  return problems;
}

void HardwareRigTask::recordCameraFrames(const std::string& folder) {
  for (Robot& robot : robots_) {
    if (robot.camera.kind != "none") robot.frames = std::make_unique<CameraFrameRecorder>(folder);
  }
}

std::vector<std::string> HardwareRigTask::deviceReport() const {
  std::vector<std::string> lines;
  for (const Robot& robot : robots_) {
    const drivers::GripperState gripper = robot.gripper->state();
    char text[200];
    std::snprintf(text, sizeof text, "%s at %s: %s, width %.1f mm, force %.2f N, %llu exchanges",
                  robot.gripperName.c_str(), robot.gripperAddress.c_str(),
                  drivers::deviceStatusName(gripper.status), gripper.width * 1000.0,
                  gripper.measuredForce,
                  static_cast<unsigned long long>(robot.gripper->exchanges()));
    lines.emplace_back(text);
    for (int k = 0; k < 2; ++k) {
      const drivers::suntouch::FingerCounters c = robot.fingertips->counters(k);
      // The rate is measured over a second: none yet right after connect().
      char rate[32] = "";
      if (c.rate > 0.0) std::snprintf(rate, sizeof rate, " (%.0f Hz)", c.rate);
      std::snprintf(text, sizeof text,
                    "%s: %ld frames%s, %ld spikes dropped, %ld corrupt, %ld timeouts",
                    robot.fingertipNames[static_cast<std::size_t>(k)].c_str(), c.frames, rate,
                    c.rejected, c.corrupt, c.timeouts);
      lines.emplace_back(text);
    }
    if (robot.vision) {
      const PortVisionCounters c = robot.vision->counters();
      std::snprintf(
          text, sizeof text,
          "%s: %s, %llu frames, %llu dropped, %llu through the pipeline, %llu failed",
          robot.cameraName.c_str(), drivers::deviceStatusName(c.status),
          static_cast<unsigned long long>(c.frames), static_cast<unsigned long long>(c.dropped),
          static_cast<unsigned long long>(c.processed), static_cast<unsigned long long>(c.failed));
      lines.emplace_back(std::string(text) + (c.lastError.empty() ? "" : " (" + c.lastError + ")"));
    }
    if (robot.frames) {
      const std::string error = robot.frames->error();
      lines.push_back(robot.cameraName + ": frames recorded to " + robot.frames->folder() + ": " +
                      std::to_string(robot.frames->written()) + " written, " +
                      std::to_string(robot.frames->dropped()) + " dropped" +
                      (error.empty() ? "" : " (stopped: " + error + ")"));
    }
  }
  return lines;
}

void HardwareRigTask::adopt(const core::ControlParameters& parameters,
                            std::uint32_t version) noexcept {
  parameterVersion_ = version;
  for (Robot& robot : robots_) robot.controller->adopt(parameters);
}

void HardwareRigTask::command(const WorkerCommand& command) noexcept {
  operatorState_.apply(command);
}

bool HardwareRigTask::finished() const noexcept {
  return operatorState_.stopped || time_ >= profile_.duration;
}

void HardwareRigTask::tick(const TickContext& context, TelemetryRecord& record) noexcept {
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {
    start_ = now;
    started_ = true;
  }
  time_ = std::chrono::duration<double>(now - start_).count();
  record.tick = context.tick;
  record.time = time_;
  record.parameterVersion = parameterVersion_;
  record.robotCount = static_cast<std::uint8_t>(robots_.size());
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& robot = robots_[i];
    ControllerTickInputs inputs = ControllerTickInputs::of(time_, context, operatorState_);
    if (robot.vision) {
      if (!visionOriginSet_) robot.vision->setOrigin(start_);  // the clock of this run
      applyCameraServo(robot.vision->latestOutput(), time_, robot.camera.staleAfter,
                       robot.controller->cameraServoing(), robot.arm->state().pose,
                       robot.gripperFromCamera, inputs, record.robots[i], robot.visionStaleTicks);
    }
    ControllerEvents events;
    robot.controller->step(inputs, record.robots[i], events);
    for (int k = 0; k < events.count; ++k) publishEvent(events.events[k]);
    if (robot.vision) robot.vision->setFramesWanted(robot.controller->cameraServoing());
    robot.arm->step(time_, context.period);
  }
  visionOriginSet_ = true;
}

}  // namespace handover::app
