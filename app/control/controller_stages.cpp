// The stages of a controller tick: the port checks, the watchdog, the act stage's commands, and
// the telemetry published by the field table.
#include "app/control/controller_stages.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace handover::app {
namespace {

bool finiteWrench(const core::Wrench& w) {
  return w.force.allFinite() && w.torque.allFinite();
}

// f̃_t and τ̃_n of one finger's load on its limit surface (0 where the LS has no maximum yet).
double normalisedForce(const core::FingerEstimate& f) {
  const core::ContactLimitSurface& ls = f.limitSurface;
  return ls.maxTangentialForce > 0.0 ? f.load.tangentialForce / ls.maxTangentialForce : 0.0;
}
double normalisedTorque(const core::FingerEstimate& f) {
  const core::ContactLimitSurface& ls = f.limitSurface;
  return ls.maxTorsion > 0.0 ? f.load.torsion / ls.maxTorsion : 0.0;
}

}  // namespace

SensedTick PortChecks::check(const drivers::FingertipSample& sample,
                             const drivers::GripperState& gripper, const drivers::ArmState& arm,
                             bool fresh, const drivers::SampleLimits& limits,
                             int plausibleTicksNeeded) noexcept {
  SensedTick s;
  s.sample = sample;
  s.gripper = gripper;
  s.arm = arm;
  s.fresh = fresh;
  s.finite = finiteWrench(sample.fingers[0]) && finiteWrench(sample.fingers[1]);
  // Each device on its own: its clock moves on with each of its samples that passes.
  const drivers::SampleFault fingertipFault =
      fresh ? drivers::checkFingertipSample(sample, limits, lastFingertipStamp_)
            : drivers::SampleFault{};
  const drivers::SampleFault gripperFault =
      drivers::checkGripperState(gripper, limits, lastGripperStamp_);
  const drivers::SampleFault armFault = drivers::checkArmState(arm, limits, lastArmStamp_);
  if (fresh && fingertipFault.ok() && std::isfinite(sample.stamp)) {
    lastFingertipStamp_ = std::max(lastFingertipStamp_, sample.stamp);
  }
  if (gripperFault.ok() && std::isfinite(gripper.stamp)) {
    lastGripperStamp_ = std::max(lastGripperStamp_, gripper.stamp);
  }
  if (armFault.ok() && std::isfinite(arm.stamp)) lastArmStamp_ = std::max(lastArmStamp_, arm.stamp);
  s.fault = !fingertipFault.ok() ? fingertipFault : !gripperFault.ok() ? gripperFault : armFault;
  s.rejected = !s.fault.ok();
  if (s.rejected) {
    lastFault_ = s.fault;
    plausibleTicks_ = 0;
    ++rejected_;
  } else if (plausibleTicks_ < plausibleTicksNeeded) {
    ++plausibleTicks_;
  }
  s.implausible = s.rejected || plausibleTicks_ < plausibleTicksNeeded;
  return s;
}

HoldReason holdReasonFor(const WatchdogFacts& f) noexcept {
  if (f.emergencyStop) return HoldReason::EmergencyStop;
  if (f.operatorHold) return HoldReason::Operator;
  if (f.fingertipStatus != drivers::DeviceStatus::Ok &&
      f.fingertipStatus != drivers::DeviceStatus::Stale) {
    return HoldReason::FingertipFault;
  }
  if (f.implausibleSample) return HoldReason::ImplausibleSample;
  if (f.gripperOrArmFault) return HoldReason::DeviceFault;
  if (f.sensorSilent) return HoldReason::SensorSilent;
  if (f.deadlineStreak) return HoldReason::DeadlineMisses;
  if (f.nonFinite) return HoldReason::NonFiniteInput;
  if (f.noiseRefused) return HoldReason::ForceNoise;  // latched: the measured noise stays
  return HoldReason::None;
}

void WatchdogCounters::update(const SensedTick& sensed) noexcept {
  staleTicks_ = sensed.fresh ? 0 : staleTicks_ + 1;
  lastSequence_ = sensed.sample.sequence;
  nonFiniteTicks_ = sensed.finite ? 0 : nonFiniteTicks_ + 1;
}

core::GripDirective gripDirectiveFor(bool holding, const core::fsm::FsmOutput& decision) noexcept {
  return holding ? core::GripDirective{core::GripMode::Hold, 0.0} : decision.grip;
}

drivers::ArmCommand armCommandFor(bool holding, const core::fsm::FsmOutput& decision,
                                  const ControllerTickInputs& inputs) noexcept {
  drivers::ArmCommand command;  // Stop
  if (holding || decision.faultHold) return command;
  const core::fsm::ArmDirective& arm = decision.arm;
  if (arm.kind == core::fsm::ArmMotionKind::Servo && inputs.servoAvailable) {
    command.kind = drivers::ArmCommand::Kind::Twist;
    command.twist = inputs.servoTwist;
  } else if (arm.kind == core::fsm::ArmMotionKind::Comply) {
    command.kind = drivers::ArmCommand::Kind::Twist;
    command.twist << arm.velocity, Eigen::Vector3d::Zero();
  } else if (arm.isRelativeMotion()) {
    command.kind = drivers::ArmCommand::Kind::RelativeMotion;
    command.displacement = arm.displacement;
    command.duration = arm.duration;
    command.returnToStart = arm.returnToStart;
    command.motionId = arm.motionId;
  }
  return command;
}

void publishTelemetry(const ControllerTick& t, RobotTelemetry& out) noexcept {
  // Every column the controller fills, from the table (the task fills the others).
#define HANDOVER_FIELD(type, member, dims, init, doc)
#define HANDOVER_COLUMN(name, unit, field, source) \
  out.field = static_cast<std::remove_reference_t<decltype(out.field)>>(source);
#define HANDOVER_TASK_COLUMN(name, unit, field)
#include "app/runtime/robot_telemetry_fields.def"
#undef HANDOVER_FIELD
#undef HANDOVER_COLUMN
#undef HANDOVER_TASK_COLUMN
}

}  // namespace handover::app
