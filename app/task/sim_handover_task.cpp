// One tick of the handover controller on the simulated world (DESIGN.md "One tick").
#include "app/task/sim_handover_task.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "app/build_folders.hpp"
#include "app/vision/camera_servo.hpp"
#include "app/vision/object_targets.hpp"
#include "core/vision/target_image.hpp"

namespace handover::app {
namespace {

using drivers::DeviceStatus;
namespace sim = drivers::sim;

// robots[0]'s camera (H2R robot, R2R receiver): the object's textured shape, the target image of
// robots[0]'s grasp (rendered at build time by handover_make_object_targets: each object's default
// grasp and the grasps of the shipped scenarios; vision/object_targets.hpp, which throws naming
// the grasps there when none matches), the pipeline with t_f, λ, ε_v.
std::unique_ptr<SimVisionStage> makeVisionStage(const sim::ScenarioSpec& scenario,
                                                const core::ControlParameters& parameters,
                                                const SimTaskOptions& options) {
  const std::string directory =
      options.targetDirectory.empty() ? std::string(buildTargetDir()) : options.targetDirectory;
  const std::string targetPath = targetImagePathFor(scenario, directory);
  SimVisionOptions vision = options.vision;
  const core::VisionPipelineConfig servo =
      cameraServoPipelineConfig(parameters, gripperFromCamera(vision.mount));
  vision.pipeline.trajectoryDuration = servo.trajectoryDuration;
  vision.pipeline.gain = servo.gain;
  vision.pipeline.epsilon = servo.epsilon;
  vision.pipeline.twistBasis = servo.twistBasis;
  vision.pipeline.errorNorm = servo.errorNorm;
  vision.camera.seed = static_cast<std::uint32_t>(scenario.seed * 2654435761u + 17u);
  core::TargetExpectation expected;
  expected.width = vision.camera.width;
  expected.height = vision.camera.height;
  const core::TargetImage target = core::loadTargetImage(targetPath, expected);
  const Eigen::Vector3d size(scenario.object.extent.x(), scenario.object.extent.y(),
                             scenario.object.width);
  return std::make_unique<SimVisionStage>(simulatedObject(scenario.object.id, size), target,
                                          vision);
}

}  // namespace

RobotControllerConfig simControllerConfig(const sim::ScenarioSpec& scenario, int index,
                                          const SimTaskOptions& options) {
  const sim::RobotSpec& spec = scenario.robots[static_cast<std::size_t>(index)];
  RobotControllerConfig config;
  switch (scenario.task) {
    case sim::TaskKind::H2R:
    case sim::TaskKind::H2RThenR2H:
      if (index == 0) config.machine = MachineKind::H2R;
      config.presentAfterReceiving = scenario.task == sim::TaskKind::H2RThenR2H;
      break;
    case sim::TaskKind::R2H:
      if (index == 0) config.machine = MachineKind::R2H;
      break;
    case sim::TaskKind::R2R:
      config.machine = index == 0 ? MachineKind::R2RReceiver : MachineKind::R2RGiver;
      break;
  }
  config.carryPause = options.carryPause;
  config.mu = spec.belief.mu;
  config.delta = spec.belief.delta;
  config.viscousPerArea = spec.belief.viscousPerArea;
  config.sigma1 = spec.belief.sigma1;
  config.objectWidth = scenario.object.width;
  config.gripperMaxForce = spec.gripper.maxForce;
  config.initialGrip = spec.startsHolding ? spec.initialGrip : 0.0;
  // The grasp point on the object (object frame, the object upright at the start, the gripper at
  // its grasp angle) → the centre of gravity as a vector from the grasp, in the grasp frame.
  sim::PlanarPose start;
  start.angle = spec.graspAngle;
  const Eigen::Vector3d towardCog =
      sim::worldFromPlane() * Eigen::Vector3d(-spec.graspPoint.x(), -spec.graspPoint.y(), 0.0);
  config.centreOfGravityInGrasp = sim::worldPose(start).linear().transpose() * towardCog;
  config.staleTicks = options.staleTicks;
  config.sampleLimits = drivers::sampleLimitsForGripper(spec.gripper.maxForce);
  if (spec.sensor.forceRange > 0.0) config.sampleLimits.fingertipForce = spec.sensor.forceRange;
  if (spec.sensor.torqueRange > 0.0) config.sampleLimits.fingertipTorque = spec.sensor.torqueRange;
  return config;
}

SimHandoverTask::SimHandoverTask(const sim::ScenarioSpec& scenario,
                                 const core::ControlParameters& parameters,
                                 std::shared_ptr<const core::LimitSurfaceCurves> curves,
                                 SimTaskOptions options)
    : scenario_(scenario),
      parameters_(parameters),
      curves_(std::move(curves)),
      options_(options),
      world_(scenario) {
  // The table is shared between runs to save building it; a run whose parameters name another
  // pressure exponent k (docs/method.md §1; a --set, a study's grid point) builds its own.
  if (!curves_ || curves_->constants().exponent != parameters.pressureExponent) {
    curves_ = std::make_shared<const core::LimitSurfaceCurves>(parameters.pressureExponent);
  }
  robotCount_ = std::min<int>(static_cast<int>(scenario.robots.size()), kMaxRobots);
  if (scenario.task == sim::TaskKind::R2R) {
    world_.setPartnerScripted(false);  // the giver's own controller drives it
  }
  for (int i = 0; i < robotCount_; ++i) {
    controllers_[i] = std::make_unique<RobotController>(
        i, curves_, parameters, simControllerConfig(scenario, i, options_), world_.sensors(i),
        world_.gripper(i), world_.arm(i));
  }
  parameterVersion_ = 0;
  // robots[0] servos to its grasp through its eye-in-hand camera as the H2R robot and as the R2R
  // receiver (docs/method.md §4); the R2H robot starts holding and has no servo phase.
  if (robotCount_ > 0 && taskServosThroughCamera(scenario.task)) {
    visionRobot_ = 0;
    vision_ = makeVisionStage(scenario, parameters, options_);
    visionStaleLimit_ =
        options_.vision.latency + options_.visionStalePeriods / options_.vision.frameRate;
    publishCameraPoses();                                      // the scene at t = 0
    if (options_.cameraSnapshots) vision_->enableSnapshots();  // before a vision thread starts
    if (options_.vision.mode == VisionMode::Thread) {
      visionThread_ = std::make_unique<VisionThread>(*vision_);
      visionThread_->start();
    }
  }
}

void SimHandoverTask::betweenTicks() noexcept {
  if (vision_ != nullptr && options_.vision.mode == VisionMode::Lockstep) vision_->stepLockstep();
}

void SimHandoverTask::publishCameraPoses() noexcept {
  if (vision_ == nullptr) return;
  CameraPoses poses;
  poses.sequence = ++posesSequence_;
  poses.time = world_.time();
  poses.gripper = PlanarPoseValue::of(world_.plant().gripper(visionRobot_).pose);  // truth: where
  poses.object = PlanarPoseValue::of(world_.plant().objectPose());  // the camera really is
  poses.framesWanted = controllers_[visionRobot_]->cameraServoing();
  vision_->publishPoses(poses);
}

void SimHandoverTask::adopt(const core::ControlParameters& parameters,
                            std::uint32_t version) noexcept {
  parameters_ = parameters;
  parameterVersion_ = version;
  for (int i = 0; i < robotCount_; ++i) controllers_[i]->adopt(parameters);
}

void SimHandoverTask::command(const WorkerCommand& command) noexcept {
  operatorState_.apply(command);
}

// An e-stop does not end the task: it keeps ticking in the safe hold (grip kept, arm stopped)
// until the operator stops it.
bool SimHandoverTask::finished() const noexcept {
  return operatorState_.stopped || world_.time() >= scenario_.duration || world_.truth().dropped;
}

std::string SimHandoverTask::forceNoiseMessage(int index) const {
  const core::ForceNoiseCheck& check = controllers_[index]->noiseCheck();
  if (check.refusal() == NoiseRefusal::None) return {};
  char text[400];
  const bool pull = check.refusal() == NoiseRefusal::PullThreshold;
  std::snprintf(text, sizeof text,
                "robot %d holds (force noise): its fingertips' noise leaves sigma_g = %.3f N on "
                "f_z^w and f_pull, which hides %s = %.3f N; a guard needs more than "
                "k_n*sigma_g = %.3f N (sensor.noise_margin %.2f) — %s",
                index, check.guardNoise(), core::noiseRefusalName(check.refusal()),
                check.hiddenForce(), check.limit(), parameters_.noiseMargin,
                pull ? "the handover does not start" : "it keeps the object");
  return text;
}

std::string SimHandoverTask::unsettledInitMessage(int index) const {
  const RobotController& robot = *controllers_[index];
  const double waited = robot.r2h().longestInitPhaseTime();
  if (robot.machine() != MachineKind::R2H || waited < kUnsettledReportTime) return {};
  const bool still = robot.r2h().state() == core::fsm::R2hState::Init;
  char text[480];
  std::snprintf(text, sizeof text,
                "robot %d waited %.1f s in R2H Init (%s) for the load to stay quiet (both "
                "contacts, |omega| < psi_omega = %.3f rad/s for %.2f s; weighing restarted %d "
                "times); the fingertips' noise leaves sigma_g = %.3f N — %s",
                index, waited, robot.r2h().longestInitPhaseWasPivoting() ? "pivoting" : "weighing",
                parameters_.slipVelocityThreshold, parameters_.settleTime,
                robot.r2h().weighingRestarts(), robot.noiseCheck().guardNoise(),
                still ? "it never weighed the object and keeps it"
                      : "the partner's handover went on meanwhile");
  return text;
}

std::string SimHandoverTask::overdueStateMessage(int index) const {
  return app::overdueStateMessage(*controllers_[index], index);
}

void SimHandoverTask::stepRobot(int index, const TickContext& context,
                                RobotTelemetry& out) noexcept {
  RobotController& controller = *controllers_[index];
  const double now = world_.time();
  ControllerTickInputs inputs = ControllerTickInputs::of(now, context, operatorState_);

  // The servo (robots[0] as the H2R robot or the R2R receiver): the camera's newest VisionOutput
  // (docs/method.md §4), its Eq. 4 twist turned into the gripper's planar twist; a missing, stale
  // or lost output is no servo (the FSM stops the arm and does not close).
  if (index == visionRobot_) {
    applyCameraServo(vision_->latestOutput(), now, visionStaleLimit_, controller.cameraServoing(),
                     world_.arm(index).state().pose, vision_->gripperFromCamera(), inputs, out,
                     visionStaleTicks_);
  }

  ControllerEvents events;
  const core::fsm::FsmOutput& decision = controller.step(inputs, out, events);
  for (int k = 0; k < events.count; ++k) publishEvent(events.events[k]);
  // The simulated human receiver's timeline starts when the object is presented (R2H Wait).
  if (decision.transition && controller.machine() == MachineKind::R2H &&
      decision.transition->toState == static_cast<std::uint8_t>(core::fsm::R2hState::Wait)) {
    world_.startReceiver();
  }

  // Truth the controller never reads: the plant's own minimum grip, searched again every
  // trueMinimumInterval and in every tick in which the grip is at or under the last value (so a
  // grip under it is scored against the load of that tick: after a hand-off the load changes
  // faster than the search interval).
  RobotTruth& truth = truth_[index];
  const sim::GripperBody& body = world_.plant().gripper(index);
  const sim::ContactPatch& pad = body.pads[0];
  const bool touching = body.normalForce[0] > 0.0;
  const bool atOrUnderTheLast = touching && 2.0 * body.normalForce[0] <= truth.trueMinimum;
  if (now >= truth.nextTrueMinimumAt || atOrUnderTheLast) {
    truth.nextTrueMinimumAt = now + options_.trueMinimumInterval;
    truth.trueMinimum = touching ? 2.0 * pad.minimumNormalForce(pad.fingertipLoad(), 100.0) : 0.0;
  }
  out.trueMinGripForce = truth.trueMinimum;
}

void SimHandoverTask::fillTruth(TelemetryRecord& record) noexcept {
  const sim::WorldTruth& truth = world_.truth();
  record.objectPosition[0] = truth.objectPose.position.x();
  record.objectPosition[1] = truth.objectPose.position.y();
  record.objectAngle = truth.objectPose.angle;
  record.dropped = truth.dropped;
  record.objectWeight = world_.plant().object().mass * sim::kGravity;
  record.giverHandForce = truth.giverHandForce;
  record.receiverHandForce = truth.receiverHandForce;
  record.giverHandSupport = 0.0;
  record.receiverHandSupport = 0.0;
  // Hands are added in the order giver, receiver (SimWorld).
  int hand = 0;
  if (world_.giver() != nullptr) {
    record.giverHandSupport = world_.plant().hand(hand++).force.y();
    record.giverPhase = static_cast<std::uint8_t>(world_.giver()->phase());
  }
  if (world_.receiver() != nullptr) {
    record.receiverHandSupport = world_.plant().hand(hand).force.y();
    record.receiverPhase = static_cast<std::uint8_t>(world_.receiver()->phase());
  }
  for (int i = 0; i < robotCount_; ++i) {
    const sim::RobotTruth& r = truth.robots[i];
    RobotTelemetry& out = record.robots[i];
    out.trueGripForce = r.gripForce;
    out.trueSlipSpeed = r.slip.linear.norm();
    out.trueSlipRate = r.slip.angular;
    out.trueContact = r.inContact;
    const sim::GripperBody& body = world_.plant().gripper(i);
    const Eigen::Matrix2d rotation = sim::rotation2(body.pose.angle);
    const sim::Vector2 onFingers =
        rotation * (body.pads[0].fingertipLoad().force + body.pads[1].fingertipLoad().force);
    out.trueSupport = -onFingers.y();
  }
}

void SimHandoverTask::tick(const TickContext& context, TelemetryRecord& record) noexcept {
  record.tick = context.tick;
  record.time = world_.time();
  record.parameterVersion = parameterVersion_;
  record.robotCount = static_cast<std::uint8_t>(robotCount_);
  for (int i = 0; i < robotCount_; ++i) stepRobot(i, context, record.robots[i]);
  world_.step(context.period);
  fillTruth(record);
  publishCameraPoses();  // what the camera sees after this tick (read by the vision step)
}

}  // namespace handover::app
