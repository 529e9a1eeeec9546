// Shared helpers of the state machines: fault checks, motion tracking, events, names.
#include "core/fsm/fsm_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace handover::core::fsm {

const char* armMotionKindName(ArmMotionKind kind) {
  switch (kind) {
    case ArmMotionKind::Stop:
      return "stop";
    case ArmMotionKind::Servo:
      return "servo";
    case ArmMotionKind::Cue:
      return "cue";
    case ArmMotionKind::MoveBack:
      return "move_back";
    case ArmMotionKind::Regrasp:
      return "regrasp";
    case ArmMotionKind::Present:
      return "present";
    case ArmMotionKind::Comply:
      return "comply";
  }
  return "unknown";
}

double TransitionEvent::value(const char* name) const {
  for (int i = 0; i < valueCount && i < kMaxValues; ++i) {
    const GuardValue& v = values[static_cast<std::size_t>(i)];
    if (v.name != nullptr && name != nullptr && std::strcmp(v.name, name) == 0) return v.value;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

namespace detail {

bool tactileUsable(const FsmInputs& in) {
  if (!in.valid) return false;
  if (!std::isfinite(in.time) || !std::isfinite(in.period) || !(in.period > 0.0)) return false;
  if (in.pullDefined && !std::isfinite(in.pullForce)) return false;
  return std::isfinite(in.verticalForce) && std::isfinite(in.gripForce) &&
         std::isfinite(in.gripForceReference) && std::isfinite(in.slipVelocity);
}

bool visionUsable(const FsmInputs& in) {
  return in.visionValid && std::isfinite(in.servoErrorNorm);
}

double effectivePull(const FsmInputs& in) {
  return in.pullDefined ? in.pullForce : 0.0;
}

bool directedDisplacement(const Eigen::Vector3d& direction, double distance,
                          Eigen::Vector3d& displacement) {
  if (!direction.allFinite() || !std::isfinite(distance)) return false;
  const double norm = direction.norm();
  if (!(norm > 1e-6)) return false;
  displacement = direction * (distance / norm);
  return true;
}

ArmDirective armComply(const Eigen::Vector3d& direction, double speed) {
  ArmDirective directive;
  Eigen::Vector3d velocity;
  if (!std::isfinite(speed) ||
      !directedDisplacement(direction, std::clamp(speed, -kMaxComplySpeed, kMaxComplySpeed),
                            velocity)) {
    return directive;  // Stop
  }
  directive.kind = ArmMotionKind::Comply;
  directive.velocity = velocity;
  return directive;
}

GripDirective gripMode(GripMode mode, double fixedForce) {
  GripDirective directive;
  directive.mode = mode;
  directive.fixedForce = fixedForce;
  return directive;
}

ArmDirective armStop() {
  return ArmDirective{};
}

ArmDirective armServo() {
  ArmDirective directive;
  directive.kind = ArmMotionKind::Servo;
  return directive;
}

FsmOutput faultHoldOutput() {
  FsmOutput out;
  out.grip = gripMode(GripMode::Hold);
  out.arm = armStop();
  out.servoEnabled = false;
  out.faultHold = true;
  return out;
}

void RelativeMotionTracker::clear() {
  active_ = ArmDirective{};
  issued_ = false;
  done_ = false;
}

void RelativeMotionTracker::interrupt() {
  if (issued_ && !done_) issued_ = false;
}

void RelativeMotionTracker::observe(std::uint32_t completedMotionId) {
  if (issued_ && !done_ && completedMotionId == active_.motionId) done_ = true;
}

ArmDirective RelativeMotionTracker::drive(ArmMotionKind kind, const Eigen::Vector3d& displacement,
                                          double duration, bool returnToStart,
                                          std::uint32_t completedMotionId) {
  if (done_) return armStop();
  if (!issued_) {
    if (!displacement.allFinite() || !std::isfinite(duration)) return armStop();
    if (displacement.isZero(0.0) || !(duration > 0.0)) {
      done_ = true;  // nothing to move
      return armStop();
    }
    ++lastId_;
    // 0 means "no motion" and the arm's last reported id must not complete the new motion.
    while (lastId_ == 0 || lastId_ == completedMotionId) ++lastId_;
    active_.kind = kind;
    active_.displacement = displacement;
    active_.duration = duration;
    active_.returnToStart = returnToStart;
    active_.motionId = lastId_;
    issued_ = true;
  }
  return active_;
}

ArmDirective RelativeMotionTracker::driveAlong(ArmMotionKind kind, const Eigen::Vector3d& direction,
                                               double distance, double duration, bool returnToStart,
                                               std::uint32_t completedMotionId) {
  if (done_ || issued_) {
    return drive(kind, Eigen::Vector3d::Zero(), duration, returnToStart, completedMotionId);
  }
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
  if (!directedDisplacement(direction, distance, displacement)) return armStop();
  return drive(kind, displacement, duration, returnToStart, completedMotionId);
}

TransitionEvent makeEvent(double time, const char* machine, const char* from, const char* to,
                          std::uint8_t fromState, std::uint8_t toState, const char* guard,
                          std::initializer_list<GuardValue> values) {
  TransitionEvent event;
  event.time = time;
  event.machine = machine;
  event.from = from;
  event.to = to;
  event.fromState = fromState;
  event.toState = toState;
  event.guard = guard;
  for (const GuardValue& v : values) {
    if (event.valueCount >= TransitionEvent::kMaxValues) break;
    event.values[static_cast<std::size_t>(event.valueCount++)] = v;
  }
  return event;
}

}  // namespace detail
}  // namespace handover::core::fsm
