// One robot's controller on its ports (robot_controller.hpp): watchdog, estimate, machine, grip
// and arm commands, telemetry.
#include "app/control/robot_controller.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/fsm/estimate_inputs.hpp"
#include "core/fsm/fsm_support.hpp"
#include "core/fsm/guards.hpp"

namespace handover::app {
namespace {

using drivers::DeviceStatus;

bool finiteWrench(const core::Wrench& w) {
  return w.force.allFinite() && w.torque.allFinite();
}

// −y_pull: from the partner toward this robot (the FSM's "backward"), horizontal.
Eigen::Vector3d retreatDirection(const Eigen::Matrix3d& worldFromGrasp) {
  Eigen::Vector3d y = worldFromGrasp.col(1);
  y.z() = 0.0;
  const double n = y.norm();
  return n > 1e-9 ? Eigen::Vector3d(-y / n) : Eigen::Vector3d(0.0, 0.0, 0.0);
}

}  // namespace

core::GraspEstimatorParameters controllerEstimatorParameters(
    const core::ControlParameters& parameters, const RobotControllerConfig& config) {
  return core::graspEstimatorParameters(parameters, config.mu, config.delta, config.viscousPerArea,
                                        config.sigma1, config.objectWidth);
}

std::string overdueStateMessage(const RobotController& controller, int robot) {
  if (!controller.stateWasOverdue()) return {};
  char text[400];
  std::snprintf(text, sizeof text,
                "robot %d stayed %.1f s in %s with both fingers on the object (fsm.state_overdue_"
                "time %.1f s): the action that state waits for did not complete in time",
                robot, controller.longestWaitInState(), controller.longestWaitState(),
                controller.parameters().stateOverdueTime);
  return text;
}

RobotController::RobotController(int index, std::shared_ptr<const core::LimitSurfaceCurves> curves,
                                 const core::ControlParameters& parameters,
                                 const RobotControllerConfig& config,
                                 drivers::FingertipSensorPort& sensors,
                                 drivers::GripperPort& gripper, drivers::ArmPort& arm)
    : index_(index),
      curves_(std::move(curves)),
      parameters_(parameters),
      config_(config),
      sensors_(sensors),
      gripper_(gripper),
      arm_(arm),
      machine_(config.machine),
      centreOfGravity_(config.centreOfGravityInGrasp) {
  // The table is shared between robots and runs to save building it; parameters that name
  // another pressure exponent k (SPEC §1; a --set, a study's grid point) get their own.
  if (!curves_ || curves_->constants().exponent != parameters.pressureExponent) {
    curves_ = std::make_shared<const core::LimitSurfaceCurves>(parameters.pressureExponent);
  }
  estimator_ = std::make_unique<core::GraspEstimator>(
      *curves_, controllerEstimatorParameters(parameters, config));
  noiseCheck_.reset(parameters);
  adopt(parameters);
  if (config.initialGrip > 0.0) grip_.reset(config.initialGrip);
}

void RobotController::adopt(const core::ControlParameters& parameters) noexcept {
  parameters_ = parameters;
  estimator_->setParameters(controllerEstimatorParameters(parameters, config_));
  core::GripControllerParameters grip = core::gripControllerParameters(parameters);
  grip.maxForce = std::min(grip.maxForce, config_.gripperMaxForce);  // the device's own limit
  grip_.setParameters(grip);
  h2r_.setParameters(parameters);
  r2h_.setParameters(parameters);
  giver_.setParameters(parameters);
  receiver_.setParameters(parameters);
}

bool RobotController::cameraServoing() const noexcept {
  switch (machine_) {
    case MachineKind::H2R:
      return h2r_.state() == core::fsm::H2rState::Init ||
             h2r_.state() == core::fsm::H2rState::Grasp;
    case MachineKind::R2RReceiver:
      return receiver_.state() == core::fsm::R2rReceiverState::Init &&
             (receiver_.initPhase() == core::fsm::R2rReceiverInitPhase::Servoing ||
              receiver_.initPhase() == core::fsm::R2rReceiverInitPhase::Closing);
    case MachineKind::R2H:
    case MachineKind::R2RGiver:
    case MachineKind::None:
      break;
  }
  return false;
}

bool RobotController::closing() const noexcept {
  switch (machine_) {
    case MachineKind::H2R:
      return h2r_.state() == core::fsm::H2rState::Grasp;
    case MachineKind::R2RReceiver:
      return receiver_.state() == core::fsm::R2rReceiverState::Init &&
             receiver_.initPhase() == core::fsm::R2rReceiverInitPhase::Closing;
    case MachineKind::R2H:
    case MachineKind::R2RGiver:
    case MachineKind::None:
      break;
  }
  return false;
}

std::uint8_t RobotController::machineState() const noexcept {
  switch (machine_) {
    case MachineKind::H2R:
      return static_cast<std::uint8_t>(h2r_.state());
    case MachineKind::R2H:
      return static_cast<std::uint8_t>(r2h_.state());
    case MachineKind::R2RGiver:
      return static_cast<std::uint8_t>(giver_.state());
    case MachineKind::R2RReceiver:
      return static_cast<std::uint8_t>(receiver_.state());
    case MachineKind::None:
      break;
  }
  return 0;
}

const char* RobotController::waitingStateName() const noexcept {
  if (machine_ == MachineKind::H2R) {
    if (h2r_.state() == core::fsm::H2rState::Grasp) return "H2R Grasp";
    if (h2r_.state() == core::fsm::H2rState::MoveBack) return "H2R MoveBack";
  }
  if (machine_ == MachineKind::R2RReceiver && closing()) return "R2R receiver Init (closing)";
  return nullptr;
}

// A state that waits on the robot's own action (the closing, the move back) should end within
// a second or so once both fingers are on the object; one that lasts fsm.state_overdue_time is
// logged once per visit (the time counts in contact and outside holds only).
void RobotController::watchState(bool inContact, bool holding, double gripForce, double period,
                                 double time, ControllerEvents& events) noexcept {
  const auto machine = static_cast<std::uint8_t>(machine_);
  const std::uint8_t state = machineState();
  const char* name = waitingStateName();
  if (machine != watchedMachine_ || state != watchedState_) {
    watchedMachine_ = machine;
    watchedState_ = state;
    waitInState_ = 0.0;
    overdueReported_ = false;
  }
  if (name == nullptr || holding || !inContact) return;
  waitInState_ += period;
  if (waitInState_ > longestWait_) {
    longestWait_ = waitInState_;
    longestWaitState_ = name;
  }
  if (overdueReported_ || waitInState_ < parameters_.stateOverdueTime) return;
  overdueReported_ = true;
  overdueEver_ = true;
  RuntimeEvent event;
  event.kind = RuntimeEvent::Kind::StateOverdue;
  event.time = time;
  event.robot = static_cast<std::uint8_t>(index_);
  event.transition = core::fsm::detail::makeEvent(time, machineKindName(machine_), name, name,
                                                  state, state, "state overdue",
                                                  {{"t_in_contact", waitInState_},
                                                   {"T_overdue", parameters_.stateOverdueTime},
                                                   {"f_n", gripForce}});
  events.add(event);
}

bool RobotController::finished() const noexcept {
  switch (machine_) {
    case MachineKind::H2R:
      return h2r_.finished();
    case MachineKind::R2H:
      return r2h_.finished();
    case MachineKind::R2RGiver:
      return giver_.finished();
    case MachineKind::R2RReceiver:
      return receiver_.finished();
    case MachineKind::None:
      break;
  }
  return false;
}

void RobotController::setHold(HoldReason reason, double time, ControllerEvents& events) noexcept {
  if (hold_ == reason) return;
  RuntimeEvent event;
  event.time = time;
  event.robot = static_cast<std::uint8_t>(index_);
  event.kind = reason == HoldReason::None ? RuntimeEvent::Kind::HoldCleared
                                          : RuntimeEvent::Kind::HoldEntered;
  event.reason = reason == HoldReason::None ? hold_ : reason;
  if (reason == HoldReason::ImplausibleSample) event.sampleFault = lastSampleFault_;
  hold_ = reason;
  events.add(event);
}

core::fsm::FsmOutput RobotController::stepMachine(const core::fsm::FsmInputs& inputs) noexcept {
  switch (machine_) {
    case MachineKind::H2R:
      return h2r_.step(inputs);
    case MachineKind::R2H:
      return r2h_.step(inputs);
    case MachineKind::R2RGiver:
      return giver_.step(inputs);
    case MachineKind::R2RReceiver:
      return receiver_.step(inputs);
    case MachineKind::None:
      break;
  }
  core::fsm::FsmOutput hold;
  hold.grip.mode = core::GripMode::Hold;
  return hold;
}

// The R2R receiver's regrasp slides the fingers toward the centre of gravity: where it began,
// and when it ends how far the arm went (in the grasp frame) — the new grasp, measured.
void RobotController::trackRegrasp(const core::fsm::TransitionEvent& transition,
                                   const drivers::ArmState& arm) noexcept {
  if (machine_ != MachineKind::R2RReceiver) return;
  const auto regrasp = static_cast<std::uint8_t>(core::fsm::R2rReceiverState::Regrasp);
  if (transition.toState == regrasp) regraspStart_ = arm.pose.translation();
  if (transition.fromState == regrasp &&
      transition.toState == static_cast<std::uint8_t>(core::fsm::R2rReceiverState::Init)) {
    const Eigen::Vector3d slide = arm.pose.translation() - regraspStart_;
    centreOfGravity_ -= arm.pose.linear().transpose() * slide;
  }
}

const core::fsm::FsmOutput& RobotController::step(const ControllerTickInputs& inputs,
                                                  RobotTelemetry& out,
                                                  ControllerEvents& events) noexcept {
  const double now = inputs.time;
  const drivers::FingertipSample sample = sensors_.latest();
  const drivers::GripperState gripper = gripper_.state();
  const drivers::ArmState arm = arm_.state();

  // The ports' samples against what the devices can produce (docs/safety.md): a rejected sample
  // reaches no estimator, filter or statistic, and the robot holds until the devices have sent
  // plausible samples for the staleness limit again.
  const bool freshSample = sample.sequence != lastSequence_;
  // Each device on its own: its clock moves on with each of its samples that passes.
  const drivers::SampleFault fingertipFault =
      freshSample ? drivers::checkFingertipSample(sample, config_.sampleLimits, lastFingertipStamp_)
                  : drivers::SampleFault{};
  const drivers::SampleFault gripperFault =
      drivers::checkGripperState(gripper, config_.sampleLimits, lastGripperStamp_);
  const drivers::SampleFault armFault =
      drivers::checkArmState(arm, config_.sampleLimits, lastArmStamp_);
  if (freshSample && fingertipFault.ok() && std::isfinite(sample.stamp)) {
    lastFingertipStamp_ = std::max(lastFingertipStamp_, sample.stamp);
  }
  if (gripperFault.ok() && std::isfinite(gripper.stamp)) {
    lastGripperStamp_ = std::max(lastGripperStamp_, gripper.stamp);
  }
  if (armFault.ok() && std::isfinite(arm.stamp)) lastArmStamp_ = std::max(lastArmStamp_, arm.stamp);
  const drivers::SampleFault& fault = !fingertipFault.ok() ? fingertipFault
                                      : !gripperFault.ok() ? gripperFault
                                                           : armFault;
  const bool rejected = !fault.ok();
  if (rejected) {
    lastSampleFault_ = fault;
    plausibleTicks_ = 0;
    ++rejectedSamples_;
  } else if (plausibleTicks_ <= config_.staleTicks) {
    ++plausibleTicks_;
  }
  const bool implausible = rejected || plausibleTicks_ <= config_.staleTicks;

  // Watchdog: a silent sensor, a device fault, deadline misses, the operator.
  staleTicks_ = freshSample ? 0 : staleTicks_ + 1;
  lastSequence_ = sample.sequence;
  const bool finite = finiteWrench(sample.fingers[0]) && finiteWrench(sample.fingers[1]);
  nonFiniteTicks_ = finite ? 0 : nonFiniteTicks_ + 1;
  // SPEC §6 checked live (core::ForceNoiseCheck): the run's first T_n of fresh samples, then
  // ψ_p — and for R2H, once Init has acquired f_z,i^w, the band of Eqs. 14–15 — against k_n·σ_g.
  const bool countNoise = freshSample && finite && !rejected;
  noiseCheck_.step(countNoise ? &sample.fingers[0] : nullptr,
                   countNoise ? &sample.fingers[1] : nullptr, parameters_, inputs.period);
  if (machine_ == MachineKind::R2H && r2h_.state() != core::fsm::R2hState::Init) {
    noiseCheck_.checkSharingBand(r2h_.initialVerticalForce(), parameters_);
  }
  HoldReason reason = HoldReason::None;
  if (inputs.emergencyStop) {
    reason = HoldReason::EmergencyStop;
  } else if (inputs.operatorHold) {
    reason = HoldReason::Operator;
  } else if (sample.status != DeviceStatus::Ok && sample.status != DeviceStatus::Stale) {
    reason = HoldReason::FingertipFault;
  } else if (implausible) {
    reason = HoldReason::ImplausibleSample;
  } else if (gripper.status != DeviceStatus::Ok || arm.status != DeviceStatus::Ok) {
    reason = HoldReason::DeviceFault;
  } else if (staleTicks_ > config_.staleTicks && now > 0.05) {
    reason = HoldReason::SensorSilent;
  } else if (inputs.deadlineMissStreak >= inputs.deadlineMissLimit) {
    reason = HoldReason::DeadlineMisses;
  } else if (nonFiniteTicks_ > config_.staleTicks) {
    reason = HoldReason::NonFiniteInput;
  } else if (noiseCheck_.refusal() != NoiseRefusal::None) {
    reason = HoldReason::ForceNoise;  // latched: the measured noise stays what it was
  }
  setHold(reason, now, events);
  const bool holding = hold_ != HoldReason::None;

  // Estimate (SPEC §1–2): the finger offset is the gripper's measured opening. A rejected tick
  // leaves the estimator as it was (the last estimate, marked invalid).
  const Eigen::Matrix3d worldFromGrasp =
      rejected ? lastWorldFromGrasp_ : Eigen::Matrix3d(arm.pose.linear());
  core::GraspEstimate e;
  if (rejected) {
    e = estimator_->estimate();
    e.valid = false;
  } else {
    lastWorldFromGrasp_ = worldFromGrasp;
    core::GraspEstimatorParameters estimatorParameters = estimator_->parameters();
    estimatorParameters.fingerOffset = gripper.width;
    estimator_->setParameters(estimatorParameters);
    e = estimator_->step(sample.fingers[0], sample.fingers[1], worldFromGrasp, inputs.period);
  }

  core::fsm::FsmInputs in;
  in.time = now;
  in.period = inputs.period;
  in.valid = !holding && e.valid && staleTicks_ <= config_.staleTicks && finite;
  core::fsm::copyEstimateInputs(e, in);
  in.gripForceReference = grip_.forceReference();
  in.visionValid = inputs.servoAvailable;
  in.servoTrajectoryEnded = inputs.servoTrajectoryEnded;
  in.servoErrorNorm = inputs.servoErrorNorm;  // Init → Grasp: t ≥ t_f ∧ ‖e‖ < ε_v
  in.completedMotionId = arm.completedMotionId;
  in.retreatDirection = retreatDirection(worldFromGrasp);
  if (machine_ == MachineKind::R2RReceiver) {
    // Toward the centre of gravity along the object (the known new grasp configuration).
    const double distance = centreOfGravity_.norm();
    in.regraspDirection = distance > 1e-9
                              ? Eigen::Vector3d(worldFromGrasp * centreOfGravity_ / distance)
                              : Eigen::Vector3d::Zero();
  }
  decision_ = stepMachine(in);
  if (decision_.transition) {
    RuntimeEvent event;
    event.kind = RuntimeEvent::Kind::Transition;
    event.time = now;
    event.robot = static_cast<std::uint8_t>(index_);
    event.transition = *decision_.transition;
    events.add(event);
    trackRegrasp(*decision_.transition, arm);
  }

  // Act: grip force reference (SPEC §3) and arm motion. A hold keeps the object (docs/safety.md):
  // the reference never falls — a closing goes on at its light closing force and completes
  // after the hold — and slip avoidance stays on while the fingertips are trusted; when they are
  // not, the reference is frozen.
  // Trusted: what the fingertips report, whatever the hold (an operator hold over a faulted
  // fingertip freezes the grip too).
  const bool estimateTrusted = e.valid && !implausible && staleTicks_ <= config_.staleTicks &&
                               finite && sample.status != DeviceStatus::Fault &&
                               sample.status != DeviceStatus::Disconnected &&
                               noiseCheck_.refusal() == NoiseRefusal::None;
  const bool grasping = estimateTrusted && e.contacts >= 2 &&
                        e.gripForce >= core::fsm::graspContactForce(parameters_.contactForceRatio,
                                                                    parameters_.closingGripForce);
  const core::GripDirective directive =
      holding ? core::GripDirective{core::GripMode::Hold, 0.0} : decision_.grip;
  const core::GripCommand grip = grip_.step(directive,
                                            {e.minGripForce, e.slipVelocity, e.freePivotForce,
                                             holding ? estimateTrusted : in.valid, grasping},
                                            inputs.period);
  watchState(estimateTrusted && e.contacts >= 2, holding, e.gripForce, inputs.period, now, events);
  drivers::GripperCommand gripperCommand;
  gripperCommand.kind =
      grip.open ? drivers::GripperCommand::Kind::Open : drivers::GripperCommand::Kind::Force;
  gripperCommand.forceReference = grip.forceReference;
  gripper_.command(gripperCommand);

  drivers::ArmCommand armCommand;
  if (!holding && !decision_.faultHold) {
    if (decision_.arm.kind == core::fsm::ArmMotionKind::Servo && inputs.servoAvailable) {
      armCommand.kind = drivers::ArmCommand::Kind::Twist;
      armCommand.twist = inputs.servoTwist;
    } else if (decision_.arm.kind == core::fsm::ArmMotionKind::Comply) {
      armCommand.kind = drivers::ArmCommand::Kind::Twist;
      armCommand.twist << decision_.arm.velocity, Eigen::Vector3d::Zero();
    } else if (decision_.arm.isRelativeMotion()) {
      armCommand.kind = drivers::ArmCommand::Kind::RelativeMotion;
      armCommand.displacement = decision_.arm.displacement;
      armCommand.duration = decision_.arm.duration;
      armCommand.returnToStart = decision_.arm.returnToStart;
      armCommand.motionId = decision_.arm.motionId;
    }
  }
  arm_.command(armCommand);

  // Telemetry of what the controller measured and decided.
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
  out.initialVerticalForce = machine_ == MachineKind::R2H
                                 ? r2h_.initialVerticalForce()
                                 : std::numeric_limits<double>::quiet_NaN();
  out.initialGripForce = machine_ == MachineKind::R2RGiver
                             ? giver_.initialGripForce()
                             : std::numeric_limits<double>::quiet_NaN();
  out.sensorStamp = sample.stamp;
  out.sensorSequence = sample.sequence;
  out.sensorStatus = static_cast<std::uint8_t>(sample.status);
  out.sampleFresh = staleTicks_ == 0 && finite && !rejected;
  out.rejectedSample = static_cast<std::uint8_t>(fault.kind);
  out.grasping = grasping;
  out.gripForce = e.gripForce;
  out.tangentialForce = e.tangentialForce;
  out.torsion = e.fingers[0].load.torsion - e.fingers[1].load.torsion;
  out.minGripForce = e.minGripForce;
  out.slipVelocity = e.slipVelocity;
  out.virtualSlipVelocity = e.virtualSlipVelocity;
  out.virtualAngle = giver_.virtualAngle();
  out.verticalForce = e.guardLoad.verticalForce;
  out.pullForce = e.guardLoad.pullForce;
  out.estimateValid = e.valid;
  switch (machine_) {
    case MachineKind::H2R:
      out.fsmState = static_cast<std::uint8_t>(h2r_.state());
      break;
    case MachineKind::R2H:
      out.fsmState = static_cast<std::uint8_t>(r2h_.state());
      break;
    case MachineKind::R2RGiver:
      out.fsmState = static_cast<std::uint8_t>(giver_.state());
      break;
    case MachineKind::R2RReceiver:
      out.fsmState = static_cast<std::uint8_t>(receiver_.state());
      break;
    case MachineKind::None:
      out.fsmState = 0;
      break;
  }
  out.machine = static_cast<std::uint8_t>(machine_);
  out.holdReason = static_cast<std::uint8_t>(hold_);
  out.guardNoise = noiseCheck_.guardNoise();
  out.noiseRefusal = static_cast<std::uint8_t>(noiseCheck_.refusal());
  out.gripMode = static_cast<std::uint8_t>(grip.mode);
  out.armMotion = static_cast<std::uint8_t>(decision_.arm.kind);
  out.servoEnabled = decision_.servoEnabled;
  out.faultHold = decision_.faultHold || holding;
  out.gripReference = grip.forceReference;
  out.dynamicForce = grip.dynamicForce;
  out.servoError = inputs.servoErrorNorm;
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
  // The state machine's inputs, so that a replay can feed them again.
  out.inputValid = in.valid;
  out.visionValid = in.visionValid;
  out.servoTrajectoryEnded = in.servoTrajectoryEnded;
  out.armMotionId = decision_.arm.isRelativeMotion() ? decision_.arm.motionId : 0;
  out.completedMotionId = in.completedMotionId;
  for (int axis = 0; axis < 3; ++axis) {
    out.retreatDirection[axis] = in.retreatDirection[axis];
    out.regraspDirection[axis] = in.regraspDirection[axis];
    out.presentDisplacement[axis] = in.presentDisplacement[axis];
  }

  // Machine hand-over: after H2R the robot carries the object, then presents it (paper §4.2).
  // After the telemetry, so that this tick's row names the machine that ran in it (a replay steps
  // the machine a row names: R2H's first step is the next tick's, live and replayed). The robot
  // knows the giver has let go: H2R's Holding means it carries the whole load.
  if (machine_ == MachineKind::H2R && config_.presentAfterReceiving && h2r_.finished()) {
    if (holdingSince_ < 0.0) holdingSince_ = now;
    if (now - holdingSince_ >= config_.carryPause) {
      machine_ = MachineKind::R2H;
      r2h_.reset();
    }
  }
  return decision_;
}

}  // namespace handover::app
