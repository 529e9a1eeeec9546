// One robot's controller on its ports (robot_controller.hpp): the tick's stages in order.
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

// −y_pull: from the partner toward this robot (the FSM's "backward"), horizontal.
Eigen::Vector3d retreatFrom(const Eigen::Matrix3d& worldFromGrasp) {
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
  // another pressure exponent k (docs/method.md §1; a --set, a study's grid point) get their own.
  if (!curves_ || curves_->constants().exponent != parameters.pressureExponent) {
    curves_ = std::make_shared<const core::LimitSurfaceCurves>(parameters.pressureExponent);
  }
  estimator_ = std::make_unique<core::GraspEstimator>(
      *curves_, controllerEstimatorParameters(parameters, config));
  active_ = machineOf(machine_);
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
  for (core::fsm::HandoverMachine* machine :
       {static_cast<core::fsm::HandoverMachine*>(&h2r_),
        static_cast<core::fsm::HandoverMachine*>(&r2h_),
        static_cast<core::fsm::HandoverMachine*>(&giver_),
        static_cast<core::fsm::HandoverMachine*>(&receiver_)}) {
    machine->setParameters(parameters);
  }
}

core::fsm::HandoverMachine* RobotController::machineOf(MachineKind kind) noexcept {
  switch (kind) {
    case MachineKind::H2R:
      return &h2r_;
    case MachineKind::R2H:
      return &r2h_;
    case MachineKind::R2RGiver:
      return &giver_;
    case MachineKind::R2RReceiver:
      return &receiver_;
    case MachineKind::None:
      break;
  }
  return nullptr;
}

bool RobotController::cameraServoing() const noexcept {
  return active_ != nullptr && active_->cameraServoing();
}

bool RobotController::closing() const noexcept {
  return active_ != nullptr && active_->closing();
}

bool RobotController::finished() const noexcept {
  return active_ != nullptr && active_->finished();
}

void RobotController::watchState(bool inContact, bool holding, double gripForce, double period,
                                 double time, ControllerEvents& events) noexcept {
  const auto machine = static_cast<std::uint8_t>(machine_);
  const std::uint8_t state = active_ != nullptr ? active_->stateValue() : 0;
  const char* name = active_ != nullptr ? active_->waitingStateName() : nullptr;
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

void RobotController::setHold(HoldReason reason, double time, ControllerEvents& events) noexcept {
  if (hold_ == reason) return;
  RuntimeEvent event;
  event.time = time;
  event.robot = static_cast<std::uint8_t>(index_);
  event.kind = reason == HoldReason::None ? RuntimeEvent::Kind::HoldCleared
                                          : RuntimeEvent::Kind::HoldEntered;
  event.reason = reason == HoldReason::None ? hold_ : reason;
  if (reason == HoldReason::ImplausibleSample) event.sampleFault = portChecks_.lastFault();
  hold_ = reason;
  events.add(event);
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

// Sense: the ports' newest samples and their checks (docs/safety.md): a rejected sample reaches
// no estimator, filter or statistic, and the robot holds until the devices have sent plausible
// samples for the staleness limit again.
SensedTick RobotController::sense() noexcept {
  const drivers::FingertipSample sample = sensors_.latest();
  const bool fresh = sample.sequence != counters_.lastSequence();
  return portChecks_.check(sample, gripper_.state(), arm_.state(), fresh, config_.sampleLimits,
                           config_.staleTicks + 1);
}

// Watch: the watchdog's counters, docs/method.md §6's noise check, and the hold reason of this
// tick.
HoldReason RobotController::watch(const SensedTick& sensed,
                                  const ControllerTickInputs& inputs) noexcept {
  counters_.update(sensed);
  // docs/method.md §6 checked live (core::ForceNoiseCheck): the run's first T_n of fresh samples,
  // then ψ_p — and for R2H, once Init has acquired f_z,i^w, the band of Eqs. 14–15 — against
  // k_n·σ_g.
  const bool countNoise = sensed.fresh && sensed.finite && !sensed.rejected;
  noiseCheck_.step(countNoise ? &sensed.sample.fingers[0] : nullptr,
                   countNoise ? &sensed.sample.fingers[1] : nullptr, parameters_, inputs.period);
  if (machine_ == MachineKind::R2H && r2h_.state() != core::fsm::R2hState::Init) {
    noiseCheck_.checkSharingBand(r2h_.initialVerticalForce(), parameters_);
  }
  WatchdogFacts facts;
  facts.emergencyStop = inputs.emergencyStop;
  facts.operatorHold = inputs.operatorHold;
  facts.fingertipStatus = sensed.sample.status;
  facts.implausibleSample = sensed.implausible;
  facts.gripperOrArmFault =
      sensed.gripper.status != DeviceStatus::Ok || sensed.arm.status != DeviceStatus::Ok;
  facts.sensorSilent = counters_.staleTicks() > config_.staleTicks && inputs.time > 0.05;
  facts.deadlineStreak = inputs.deadlineMissStreak >= inputs.deadlineMissLimit;
  facts.nonFinite = counters_.nonFiniteTicks() > config_.staleTicks;
  facts.noiseRefused = noiseCheck_.refusal() != NoiseRefusal::None;
  return holdReasonFor(facts);
}

// Estimate (docs/method.md §1–2): the finger offset is the gripper's measured opening. A rejected
// tick leaves the estimator as it was (the last estimate, marked invalid). Whether the estimate is
// trusted follows the fingertips, whatever the hold (an operator hold over a faulted fingertip
// freezes the grip too), and whether the robot grasps the object by it.
void RobotController::estimate(const SensedTick& sensed, ControllerTick& tick) noexcept {
  const Eigen::Matrix3d worldFromGrasp =
      sensed.rejected ? lastWorldFromGrasp_ : Eigen::Matrix3d(sensed.arm.pose.linear());
  if (sensed.rejected) {
    tick.estimate = estimator_->estimate();
    tick.estimate.valid = false;
  } else {
    lastWorldFromGrasp_ = worldFromGrasp;
    core::GraspEstimatorParameters estimatorParameters = estimator_->parameters();
    estimatorParameters.fingerOffset = sensed.gripper.width;
    estimator_->setParameters(estimatorParameters);
    tick.estimate = estimator_->step(sensed.sample.fingers[0], sensed.sample.fingers[1],
                                     worldFromGrasp, tick.inputs.period);
  }
  const core::GraspEstimate& e = tick.estimate;
  const bool fingertipsFaulted = sensed.sample.status == DeviceStatus::Fault ||
                                 sensed.sample.status == DeviceStatus::Disconnected;
  estimateTrusted_ = e.valid && !sensed.implausible &&
                     counters_.staleTicks() <= config_.staleTicks && sensed.finite &&
                     !fingertipsFaulted && noiseCheck_.refusal() == NoiseRefusal::None;
  tick.grasping = estimateTrusted_ && e.contacts >= 2 &&
                  e.gripForce >= core::fsm::graspContactForce(parameters_.contactForceRatio,
                                                              parameters_.closingGripForce);

  // The machine's inputs (fsm_types.hpp).
  core::fsm::FsmInputs& in = tick.machineInputs;
  in.time = tick.inputs.time;
  in.period = tick.inputs.period;
  in.valid =
      !tick.holding && e.valid && counters_.staleTicks() <= config_.staleTicks && sensed.finite;
  core::fsm::copyEstimateInputs(e, in);
  in.gripForceReference = grip_.forceReference();
  in.visionValid = tick.inputs.servoAvailable;
  in.servoTrajectoryEnded = tick.inputs.servoTrajectoryEnded;
  in.servoErrorNorm = tick.inputs.servoErrorNorm;  // Init → Grasp: t ≥ t_f ∧ ‖e‖ < ε_v
  in.completedMotionId = sensed.arm.completedMotionId;
  in.retreatDirection = retreatFrom(worldFromGrasp);
  if (machine_ == MachineKind::R2RReceiver) {
    // Toward the centre of gravity along the object (the known new grasp configuration).
    const double distance = centreOfGravity_.norm();
    in.regraspDirection = distance > 1e-9
                              ? Eigen::Vector3d(worldFromGrasp * centreOfGravity_ / distance)
                              : Eigen::Vector3d::Zero();
  }
}

// Decide: the active machine steps (a fault tick of its own when the inputs are not valid); its
// transition is an event.
void RobotController::decide(const SensedTick& sensed, ControllerTick& tick,
                             ControllerEvents& events) noexcept {
  if (active_ != nullptr) {
    decision_ = active_->step(tick.machineInputs);
  } else {
    decision_ = core::fsm::FsmOutput{};
    decision_.grip.mode = core::GripMode::Hold;
  }
  tick.decision = decision_;
  if (decision_.transition) {
    RuntimeEvent event;
    event.kind = RuntimeEvent::Kind::Transition;
    event.time = tick.inputs.time;
    event.robot = static_cast<std::uint8_t>(index_);
    event.transition = *decision_.transition;
    events.add(event);
    trackRegrasp(*decision_.transition, sensed.arm);
  }
}

// Act: the grip force reference (docs/method.md §3) and the arm's motion, to the ports. A hold
// keeps the object (docs/safety.md): the reference never falls — a closing goes on at its light
// closing force and completes after the hold — and slip avoidance stays on while the fingertips are
// trusted; when they are not, the reference is frozen.
void RobotController::act(ControllerTick& tick, ControllerEvents& events) noexcept {
  const core::GraspEstimate& e = tick.estimate;
  tick.grip =
      grip_.step(gripDirectiveFor(tick.holding, decision_),
                 {e.minGripForce, e.slipVelocity, e.freePivotForce,
                  tick.holding ? estimateTrusted_ : tick.machineInputs.valid, tick.grasping},
                 tick.inputs.period);
  watchState(estimateTrusted_ && e.contacts >= 2, tick.holding, e.gripForce, tick.inputs.period,
             tick.inputs.time, events);
  drivers::GripperCommand gripperCommand;
  gripperCommand.kind =
      tick.grip.open ? drivers::GripperCommand::Kind::Open : drivers::GripperCommand::Kind::Force;
  gripperCommand.forceReference = tick.grip.forceReference;
  gripper_.command(gripperCommand);
  arm_.command(armCommandFor(tick.holding, decision_, tick.inputs));
}

// Machine hand-over: after H2R the robot carries the object, then presents it (paper §4.2).
// After the telemetry, so that this tick's row names the machine that ran in it (a replay steps
// the machine a row names: R2H's first step is the next tick's, live and replayed). The robot
// knows the giver has let go: H2R's Holding means it carries the whole load.
void RobotController::handOverMachine(double time) noexcept {
  if (machine_ != MachineKind::H2R || !config_.presentAfterReceiving || !h2r_.finished()) return;
  if (holdingSince_ < 0.0) holdingSince_ = time;
  if (time - holdingSince_ >= config_.carryPause) {
    machine_ = MachineKind::R2H;
    r2h_.reset();
    active_ = machineOf(machine_);
  }
}

const core::fsm::FsmOutput& RobotController::step(const ControllerTickInputs& inputs,
                                                  RobotTelemetry& out,
                                                  ControllerEvents& events) noexcept {
  ControllerTick tick;
  tick.inputs = inputs;
  const SensedTick sensed = sense();
  setHold(watch(sensed, inputs), inputs.time, events);
  tick.hold = hold_;
  tick.holding = hold_ != HoldReason::None;
  estimate(sensed, tick);
  decide(sensed, tick, events);
  act(tick, events);

  // Publish: the whole tick into the telemetry (robot_telemetry_fields.def).
  tick.sample = sensed.sample;
  tick.gripper = sensed.gripper;
  tick.arm = sensed.arm;
  tick.armRotation = Eigen::Quaterniond(sensed.arm.pose.linear());
  tick.sampleFault = sensed.fault;
  tick.sampleFresh = counters_.staleTicks() == 0 && sensed.finite && !sensed.rejected;
  tick.guardNoise = noiseCheck_.guardNoise();
  tick.noiseRefusal = noiseCheck_.refusal();
  tick.machine = static_cast<std::uint8_t>(machine_);
  tick.machineState = active_ != nullptr ? active_->stateValue() : 0;
  tick.virtualAngle = giver_.virtualAngle();
  tick.initialVerticalForce = machine_ == MachineKind::R2H
                                  ? r2h_.initialVerticalForce()
                                  : std::numeric_limits<double>::quiet_NaN();
  tick.initialGripForce = machine_ == MachineKind::R2RGiver
                              ? giver_.initialGripForce()
                              : std::numeric_limits<double>::quiet_NaN();
  publishTelemetry(tick, out);

  handOverMachine(inputs.time);
  return decision_;
}

}  // namespace handover::app
