// One tick of the handover controller on the simulated world (DESIGN.md "One tick").
#include "task/sim_handover_task.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "build_folders.hpp"
#include "fsm/estimate_inputs.hpp"
#include "vision/object_targets.hpp"
#include "vision/target_image.hpp"

namespace handover::app {
namespace {

using drivers::DeviceStatus;
namespace sim = drivers::sim;

bool finiteWrench(const core::Wrench& w) {
  return w.force.allFinite() && w.torque.allFinite();
}

sim::PlanarPose planarPose(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d r = sim::worldFromPlane().transpose() * pose.linear();
  const Eigen::Vector3d p = sim::worldFromPlane().transpose() * pose.translation();
  return {sim::Vector2(p.x(), p.y()), std::atan2(r(1, 0), r(0, 0))};
}

// −y_pull: from the partner toward this robot (the FSM's "backward").
Eigen::Vector3d retreatDirection(const Eigen::Matrix3d& worldFromGrasp) {
  Eigen::Vector3d y = worldFromGrasp.col(1);
  y.z() = 0.0;
  const double n = y.norm();
  return n > 1e-9 ? Eigen::Vector3d(-y / n) : Eigen::Vector3d(0.0, 0.0, 0.0);
}

// The robot's estimator on what its controller believes of the fingertips' friction (the object
// database's entry, RobotSpec::belief), never on the simulated world's own pad.
core::GraspEstimatorParameters estimatorParameters(const core::ControlParameters& parameters,
                                                   const sim::RobotSpec& spec,
                                                   double fingerOffset) {
  return core::graspEstimatorParameters(parameters, spec.belief.mu, spec.belief.delta,
                                        spec.belief.viscousPerArea, spec.belief.sigma1,
                                        fingerOffset);
}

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
  vision.pipeline.trajectoryDuration = parameters.servoTrajectoryTime;  // t_f, Eq. 5
  vision.pipeline.gain = parameters.servoGain;                          // λ, Eq. 4
  vision.pipeline.epsilon = parameters.servoTolerance;                  // ε_v, Eq. 7
  vision.camera.seed = static_cast<std::uint32_t>(scenario.seed * 2654435761u + 17u);
  // The planar arm moves the camera in three directions only: Eq. 4 solves for those (instead
  // of projecting a six-DoF twist, whose out-of-plane part would pull the in-plane motion off
  // the grasp), and the grasp guard reads the part of ‖e‖ those motions can reduce — the rest
  // is the fit's out-of-plane estimation error, which no planar motion removes.
  vision.pipeline.twistBasis = planarCameraTwistBasis(gripperFromCamera(vision.mount));
  vision.pipeline.errorNorm = core::ServoErrorNorm::ReachableRms;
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
  // pressure exponent k (SPEC §1; a --set, a study's grid point) builds its own.
  if (!curves_ || curves_->constants().exponent != parameters.pressureExponent) {
    curves_ = std::make_shared<const core::LimitSurfaceCurves>(parameters.pressureExponent);
  }
  robotCount_ = std::min<int>(static_cast<int>(scenario.robots.size()), kMaxRobots);
  for (int i = 0; i < robotCount_; ++i) {
    const sim::RobotSpec& spec = scenario.robots[i];
    Robot& robot = robots_[i];
    robot.estimator = std::make_unique<core::GraspEstimator>(
        *curves_, estimatorParameters(parameters, spec, scenario.object.width));
    robot.noiseCheck.reset(parameters);
    graspPoints_[i] = spec.graspPoint;
  }
  switch (scenario.task) {
    case sim::TaskKind::H2R:
    case sim::TaskKind::H2RThenR2H:
      robots_[0].machine = MachineKind::H2R;
      break;
    case sim::TaskKind::R2H:
      robots_[0].machine = MachineKind::R2H;
      break;
    case sim::TaskKind::R2R:
      robots_[0].machine = MachineKind::R2RReceiver;
      if (robotCount_ > 1) robots_[1].machine = MachineKind::R2RGiver;
      world_.setPartnerScripted(false);  // the giver's own controller drives it
      break;
  }
  adopt(parameters, 0);
  for (int i = 0; i < robotCount_; ++i) {
    Robot& robot = robots_[i];
    if (scenario.robots[i].startsHolding) robot.grip.reset(scenario.robots[i].initialGrip);
  }
  // robots[0] servos to its grasp through its eye-in-hand camera as the H2R robot and as the R2R
  // receiver (SPEC §4); the R2H robot starts holding and has no servo phase.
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
  const Robot& robot = robots_[visionRobot_];
  CameraPoses poses;
  poses.sequence = ++posesSequence_;
  poses.time = world_.time();
  poses.gripper = PlanarPoseValue::of(world_.plant().gripper(visionRobot_).pose);  // truth: where
  poses.object = PlanarPoseValue::of(world_.plant().objectPose());  // the camera really is
  poses.framesWanted = cameraServoing(robot);
  vision_->publishPoses(poses);
}

// The phases in which the servo runs on the camera's outputs: H2R Init and Grasp (servoing stays
// on while closing), R2R receiver Init while servoing and closing (R2rReceiverInitPhase).
bool SimHandoverTask::cameraServoing(const Robot& robot) const noexcept {
  switch (robot.machine) {
    case MachineKind::H2R:
      return robot.h2r.state() == core::fsm::H2rState::Init ||
             robot.h2r.state() == core::fsm::H2rState::Grasp;
    case MachineKind::R2RReceiver:
      return robot.receiver.state() == core::fsm::R2rReceiverState::Init &&
             (robot.receiver.initPhase() == core::fsm::R2rReceiverInitPhase::Servoing ||
              robot.receiver.initPhase() == core::fsm::R2rReceiverInitPhase::Closing);
    case MachineKind::R2H:
    case MachineKind::R2RGiver:
    case MachineKind::None:
      break;
  }
  return false;
}

void SimHandoverTask::adopt(const core::ControlParameters& parameters,
                            std::uint32_t version) noexcept {
  parameters_ = parameters;
  parameterVersion_ = version;
  for (int i = 0; i < robotCount_; ++i) {
    Robot& robot = robots_[i];
    const sim::RobotSpec& spec = scenario_.robots[i];
    robot.estimator->setParameters(estimatorParameters(parameters, spec, scenario_.object.width));
    core::GripControllerParameters grip = core::gripControllerParameters(parameters);
    grip.maxForce = std::min(grip.maxForce, spec.gripper.maxForce);  // the device's own limit
    robot.grip.setParameters(grip);
    robot.h2r.setParameters(parameters);
    robot.r2h.setParameters(parameters);
    robot.giver.setParameters(parameters);
    robot.receiver.setParameters(parameters);
  }
}

void SimHandoverTask::command(const WorkerCommand& command) noexcept {
  switch (command.kind) {
    case WorkerCommand::Kind::Start:
      stopped_ = false;
      break;
    case WorkerCommand::Kind::Stop:
      stopped_ = true;
      break;
    case WorkerCommand::Kind::Hold:
      operatorHold_ = true;
      break;
    case WorkerCommand::Kind::Resume:
      if (!emergencyStop_) operatorHold_ = false;
      break;
    case WorkerCommand::Kind::EmergencyStop:
      emergencyStop_ = true;
      break;
  }
}

// An e-stop does not end the task: it keeps ticking in the safe hold (grip kept, arm stopped)
// until the operator stops it.
bool SimHandoverTask::finished() const noexcept {
  return stopped_ || world_.time() >= scenario_.duration || world_.truth().dropped;
}

void SimHandoverTask::setHold(int index, HoldReason reason) noexcept {
  Robot& robot = robots_[index];
  if (robot.hold == reason) return;
  RuntimeEvent event;
  event.time = world_.time();
  event.robot = static_cast<std::uint8_t>(index);
  event.kind = reason == HoldReason::None ? RuntimeEvent::Kind::HoldCleared
                                          : RuntimeEvent::Kind::HoldEntered;
  event.reason = reason == HoldReason::None ? robot.hold : reason;
  robot.hold = reason;
  publishEvent(event);
}

core::fsm::FsmOutput SimHandoverTask::stepMachine(Robot& robot,
                                                  const core::fsm::FsmInputs& inputs) noexcept {
  switch (robot.machine) {
    case MachineKind::H2R:
      return robot.h2r.step(inputs);
    case MachineKind::R2H:
      return robot.r2h.step(inputs);
    case MachineKind::R2RGiver:
      return robot.giver.step(inputs);
    case MachineKind::R2RReceiver:
      return robot.receiver.step(inputs);
    case MachineKind::None:
      break;
  }
  core::fsm::FsmOutput hold;
  hold.grip.mode = core::GripMode::Hold;
  return hold;
}

std::string SimHandoverTask::forceNoiseMessage(int index) const {
  const core::ForceNoiseCheck& check = robots_[index].noiseCheck;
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
  const Robot& robot = robots_[index];
  const double waited = robot.r2h.longestInitPhaseTime();
  if (robot.machine != MachineKind::R2H || waited < kUnsettledReportTime) return {};
  const bool still = robot.r2h.state() == core::fsm::R2hState::Init;
  char text[480];
  std::snprintf(text, sizeof text,
                "robot %d waited %.1f s in R2H Init (%s) for the load to stay quiet (both "
                "contacts, |omega| < psi_omega = %.3f rad/s for %.2f s; weighing restarted %d "
                "times); the fingertips' noise leaves sigma_g = %.3f N — %s",
                index, waited, robot.r2h.longestInitPhaseWasPivoting() ? "pivoting" : "weighing",
                parameters_.slipVelocityThreshold, parameters_.settleTime,
                robot.r2h.weighingRestarts(), robot.noiseCheck.guardNoise(),
                still ? "it never weighed the object and keeps it"
                      : "the partner's handover went on meanwhile");
  return text;
}

void SimHandoverTask::stepRobot(int index, const TickContext& context,
                                RobotTelemetry& out) noexcept {
  Robot& robot = robots_[index];
  const double now = world_.time();
  const drivers::FingertipSample sample = world_.sensors(index).latest();
  const drivers::GripperState gripper = world_.gripper(index).state();
  const drivers::ArmState arm = world_.arm(index).state();

  // Watchdog: a silent sensor, a device fault, deadline misses, the operator.
  const bool freshSample = sample.sequence != robot.lastSequence;
  robot.staleTicks = freshSample ? 0 : robot.staleTicks + 1;
  robot.lastSequence = sample.sequence;
  const bool finite = finiteWrench(sample.fingers[0]) && finiteWrench(sample.fingers[1]);
  robot.nonFiniteTicks = finite ? 0 : robot.nonFiniteTicks + 1;
  // SPEC §6 checked live (core::ForceNoiseCheck): the run's first T_n of fresh samples, then
  // ψ_p — and for R2H, once Init has acquired f_z,i^w, the band of Eqs. 14–15 — against k_n·σ_g.
  const bool countNoise = freshSample && finite;
  robot.noiseCheck.step(countNoise ? &sample.fingers[0] : nullptr,
                        countNoise ? &sample.fingers[1] : nullptr, parameters_, context.period);
  if (robot.machine == MachineKind::R2H && robot.r2h.state() != core::fsm::R2hState::Init) {
    robot.noiseCheck.checkSharingBand(robot.r2h.initialVerticalForce(), parameters_);
  }
  HoldReason reason = HoldReason::None;
  if (emergencyStop_) {
    reason = HoldReason::EmergencyStop;
  } else if (operatorHold_) {
    reason = HoldReason::Operator;
  } else if (gripper.status != DeviceStatus::Ok || arm.status != DeviceStatus::Ok ||
             (sample.status != DeviceStatus::Ok && sample.status != DeviceStatus::Stale)) {
    reason = HoldReason::DeviceFault;
  } else if (robot.staleTicks > options_.staleTicks && now > 0.05) {
    reason = HoldReason::SensorSilent;
  } else if (context.deadlineMissStreak >= context.deadlineMissLimit) {
    reason = HoldReason::DeadlineMisses;
  } else if (robot.nonFiniteTicks > options_.staleTicks) {
    reason = HoldReason::NonFiniteInput;
  } else if (robot.noiseCheck.refusal() != NoiseRefusal::None) {
    reason = HoldReason::ForceNoise;  // latched: the measured noise stays what it was
  }
  setHold(index, reason);
  const bool holding = robot.hold != HoldReason::None;

  // Estimate (SPEC §1–2): the finger offset is the gripper's measured opening.
  const Eigen::Matrix3d worldFromGrasp = arm.pose.linear();
  core::GraspEstimatorParameters estimatorParameters = robot.estimator->parameters();
  estimatorParameters.fingerOffset = gripper.width;
  robot.estimator->setParameters(estimatorParameters);
  const core::GraspEstimate& e =
      robot.estimator->step(sample.fingers[0], sample.fingers[1], worldFromGrasp, context.period);

  // The servo (robots[0] as the H2R robot or the R2R receiver): the camera's newest VisionOutput
  // (SPEC §4), its Eq. 4 twist turned into the gripper's planar twist; a missing, stale or lost
  // output is no servo (the FSM stops the arm and does not close).
  const sim::PlanarPose pose = planarPose(arm.pose);
  bool servoAvailable = false;
  sim::PlanarTwist servoTwist;
  double servoErrorNorm = 0.0;
  bool servoTrajectoryEnded = false;
  if (index == visionRobot_) {
    const core::VisionOutput& vision = vision_->latestOutput();  // triple buffer: no allocation
    const bool fresh = vision.frameCount > 0 && now - vision.stamp <= visionStaleLimit_;
    servoAvailable = fresh && !vision.objectLost;
    servoErrorNorm = vision.errorNorm;
    servoTrajectoryEnded = vision.trajectoryEnded;
    if (servoAvailable) {
      servoTwist = gripperTwistFromCamera(vision.twist, pose.angle, vision_->gripperFromCamera());
    }
    out.visionFrames = vision.frameCount;
    out.visionStamp = vision.stamp;
    out.visionGraspReached = servoAvailable && vision.graspReached;
    // While the servo needs the camera (cameraServoing), an output too old to use — or none by
    // the time one is due — is a counted, visible condition, not a silent stop: a slow vision
    // thread (a loaded machine in real time) shows here.
    out.visionStale = cameraServoing(robot) && !fresh && now > visionStaleLimit_;
    if (out.visionStale) ++visionStaleTicks_;
    out.visionStaleTicks = visionStaleTicks_;
  }

  core::fsm::FsmInputs in;
  in.time = now;
  in.period = context.period;
  in.valid = !holding && e.valid && robot.staleTicks <= options_.staleTicks && finite;
  core::fsm::copyEstimateInputs(e, in);
  in.gripForceReference = robot.grip.forceReference();
  in.visionValid = servoAvailable;
  in.servoTrajectoryEnded = servoTrajectoryEnded;
  in.servoErrorNorm = servoErrorNorm;  // Init → Grasp: t ≥ t_f ∧ ‖e‖ < ε_v (graspReached)
  in.completedMotionId = arm.completedMotionId;
  in.retreatDirection = retreatDirection(worldFromGrasp);
  if (robot.machine == MachineKind::R2RReceiver) {
    // Toward the centre of gravity along the object (the known new grasp configuration).
    const sim::Vector2 towardCog =
        sim::rotation2(world_.plant().objectPose().angle) * (-graspPoints_[index]).normalized();
    in.regraspDirection =
        sim::worldFromPlane() * Eigen::Vector3d(towardCog.x(), towardCog.y(), 0.0);
  }
  core::fsm::FsmOutput decision = stepMachine(robot, in);
  if (decision.transition) {
    RuntimeEvent event;
    event.kind = RuntimeEvent::Kind::Transition;
    event.time = now;
    event.robot = static_cast<std::uint8_t>(index);
    event.transition = *decision.transition;
    publishEvent(event);
    // The R2R receiver's regrasp slides the fingers 2.5 cm toward the CoG: its grasp point moves.
    if (robot.machine == MachineKind::R2RReceiver &&
        decision.transition->toState ==
            static_cast<std::uint8_t>(core::fsm::R2rReceiverState::Init) &&
        decision.transition->fromState ==
            static_cast<std::uint8_t>(core::fsm::R2rReceiverState::Regrasp)) {
      graspPoints_[index] = world_.plant().toObject(world_.armModel(index).pose().position);
    }
    if (robot.machine == MachineKind::R2H &&
        decision.transition->toState == static_cast<std::uint8_t>(core::fsm::R2hState::Wait)) {
      world_.startReceiver();  // the receiver's timeline starts when the object is presented
    }
  }

  // Act: grip force reference (SPEC §3) and arm motion.
  const core::GripDirective directive =
      holding ? core::GripDirective{core::GripMode::Hold, 0.0} : decision.grip;
  const core::GripCommand grip = robot.grip.step(
      directive, {e.minGripForce, e.slipVelocity, e.freePivotForce, in.valid}, context.period);
  drivers::GripperCommand gripperCommand;
  gripperCommand.kind =
      grip.open ? drivers::GripperCommand::Kind::Open : drivers::GripperCommand::Kind::Force;
  gripperCommand.forceReference = grip.forceReference;
  world_.gripper(index).command(gripperCommand);

  drivers::ArmCommand armCommand;
  if (!holding && !decision.faultHold) {
    if (decision.arm.kind == core::fsm::ArmMotionKind::Servo && servoAvailable) {
      const Eigen::Vector3d linear =
          sim::worldFromPlane() *
          Eigen::Vector3d(servoTwist.linear.x(), servoTwist.linear.y(), 0.0);
      const Eigen::Vector3d angular =
          sim::worldFromPlane() * Eigen::Vector3d(0.0, 0.0, servoTwist.angular);
      armCommand.kind = drivers::ArmCommand::Kind::Twist;
      armCommand.twist << linear, angular;
    } else if (decision.arm.kind == core::fsm::ArmMotionKind::Comply) {
      armCommand.kind = drivers::ArmCommand::Kind::Twist;
      armCommand.twist << decision.arm.velocity, Eigen::Vector3d::Zero();
    } else if (decision.arm.isRelativeMotion()) {
      armCommand.kind = drivers::ArmCommand::Kind::RelativeMotion;
      armCommand.displacement = decision.arm.displacement;
      armCommand.duration = decision.arm.duration;
      armCommand.returnToStart = decision.arm.returnToStart;
      armCommand.motionId = decision.arm.motionId;
      robot.sentMotionId = decision.arm.motionId;
    }
  }
  world_.arm(index).command(armCommand);

  // Truth the controller never reads: the plant's own minimum grip, refreshed at a low rate.
  const sim::GripperBody& body = world_.plant().gripper(index);
  if (now >= robot.nextTrueMinimumAt) {
    robot.nextTrueMinimumAt = now + options_.trueMinimumInterval;
    robot.trueMinimum = body.normalForce[0] > 0.0 ? 2.0 * body.pads[0].minimumNormalForce(
                                                              body.pads[0].fingertipLoad(), 100.0)
                                                  : 0.0;
  }

  // Telemetry.
  for (int finger = 0; finger < 2; ++finger) {
    for (int axis = 0; axis < 3; ++axis) {
      out.wrench[finger][axis] = sample.fingers[finger].force[axis];
      out.wrench[finger][axis + 3] = sample.fingers[finger].torque[axis];
    }
    const core::FingerEstimate& f = e.fingers[finger];
    const core::ContactLimitSurface& ls = f.limitSurface;
    out.fingerCor[finger] = ls.cor;
    out.fingerNormalForce[finger] = f.load.normalForce;
    out.fingerLoaded[finger] = ls.status == core::ContactStatus::Loaded;
    out.fingerNormalisedForce[finger] =
        ls.maxTangentialForce > 0.0 ? f.load.tangentialForce / ls.maxTangentialForce : 0.0;
    out.fingerNormalisedTorque[finger] = ls.maxTorsion > 0.0 ? f.load.torsion / ls.maxTorsion : 0.0;
    out.fingerMinGripForce[finger] = ls.minGripForce;
    out.fingerInside[finger] = ls.inside;
  }
  out.initialVerticalForce = robot.machine == MachineKind::R2H
                                 ? robot.r2h.initialVerticalForce()
                                 : std::numeric_limits<double>::quiet_NaN();
  out.initialGripForce = robot.machine == MachineKind::R2RGiver
                             ? robot.giver.initialGripForce()
                             : std::numeric_limits<double>::quiet_NaN();
  out.sensorStamp = sample.stamp;
  out.sensorSequence = sample.sequence;
  out.sensorStatus = static_cast<std::uint8_t>(sample.status);
  out.sampleFresh = robot.staleTicks == 0 && finite;
  out.gripForce = e.gripForce;
  out.tangentialForce = e.tangentialForce;
  out.torsion = e.fingers[0].load.torsion - e.fingers[1].load.torsion;
  out.minGripForce = e.minGripForce;
  out.slipVelocity = e.slipVelocity;
  out.virtualSlipVelocity = e.virtualSlipVelocity;
  out.virtualAngle = robot.giver.virtualAngle();
  out.verticalForce = e.guardLoad.verticalForce;
  out.pullForce = e.guardLoad.pullForce;
  out.estimateValid = e.valid;
  switch (robot.machine) {
    case MachineKind::H2R:
      out.fsmState = static_cast<std::uint8_t>(robot.h2r.state());
      break;
    case MachineKind::R2H:
      out.fsmState = static_cast<std::uint8_t>(robot.r2h.state());
      break;
    case MachineKind::R2RGiver:
      out.fsmState = static_cast<std::uint8_t>(robot.giver.state());
      break;
    case MachineKind::R2RReceiver:
      out.fsmState = static_cast<std::uint8_t>(robot.receiver.state());
      break;
    case MachineKind::None:
      out.fsmState = 0;
      break;
  }
  out.machine = static_cast<std::uint8_t>(robot.machine);
  out.holdReason = static_cast<std::uint8_t>(robot.hold);
  out.guardNoise = robot.noiseCheck.guardNoise();
  out.noiseRefusal = static_cast<std::uint8_t>(robot.noiseCheck.refusal());
  out.gripMode = static_cast<std::uint8_t>(grip.mode);
  out.armMotion = static_cast<std::uint8_t>(decision.arm.kind);
  out.servoEnabled = decision.servoEnabled;
  out.faultHold = decision.faultHold || holding;
  out.gripReference = grip.forceReference;
  out.dynamicForce = grip.dynamicForce;
  out.servoError = servoErrorNorm;
  out.gripperWidth = gripper.width;
  out.gripperMeasuredForce = gripper.measuredForce;
  const Eigen::Quaterniond q(arm.pose.linear());
  out.armPosition[0] = arm.pose.translation().x();
  out.armPosition[1] = arm.pose.translation().y();
  out.armPosition[2] = arm.pose.translation().z();
  out.armOrientation[0] = q.w();
  out.armOrientation[1] = q.x();
  out.armOrientation[2] = q.y();
  out.armOrientation[3] = q.z();
  out.trueMinGripForce = robot.trueMinimum;
  // The state machine's inputs, so that a replay can feed them again.
  out.inputValid = in.valid;
  out.visionValid = in.visionValid;
  out.servoTrajectoryEnded = in.servoTrajectoryEnded;
  out.armMotionId = decision.arm.isRelativeMotion() ? decision.arm.motionId : 0;
  out.completedMotionId = in.completedMotionId;
  for (int axis = 0; axis < 3; ++axis) {
    out.retreatDirection[axis] = in.retreatDirection[axis];
    out.regraspDirection[axis] = in.regraspDirection[axis];
    out.presentDisplacement[axis] = in.presentDisplacement[axis];
  }

  // Machine hand-over: after H2R the robot carries the object, then presents it (paper §4.2).
  // After the telemetry, so that this tick's row names the machine that ran in it (a replay steps
  // the machine a row names: R2H's first step is the next tick's, live and replayed).
  if (robot.machine == MachineKind::H2R && robot.h2r.finished() &&
      scenario_.task == sim::TaskKind::H2RThenR2H) {
    if (robot.holdingSince < 0.0) robot.holdingSince = now;
    const bool giverGone =
        world_.giver() == nullptr || world_.giver()->phase() == sim::HumanGiver::Phase::Gone;
    if (giverGone && now - robot.holdingSince >= options_.carryPause) {
      robot.machine = MachineKind::R2H;
      robot.r2h.reset();
    }
  }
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
