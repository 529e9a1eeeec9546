// Small building blocks the four state machines share: the fault checks of a tick, a settle
// timer ("load stable"), the tracker of relative arm motions by id, and the event builder.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <initializer_list>

#include "fsm/fsm_types.hpp"

namespace handover::core::fsm::detail {

// valid, a finite time, a finite positive period and finite tactile/gripper estimates
// (f_z^w, f_pull when defined, f_n, its reference, ω).
bool tactileUsable(const FsmInputs& in);
// visionValid and a finite ‖e‖.
bool visionUsable(const FsmInputs& in);
// f_pull, or 0 when the pull direction is undefined (grasp y axis vertical).
double effectivePull(const FsmInputs& in);
// distance·direction/|direction|; false when the direction is not finite or (nearly) zero.
bool directedDisplacement(const Eigen::Vector3d& direction, double distance,
                          Eigen::Vector3d& displacement);

// The directive of a fault tick: keep the grip (Hold), stop the arm, servo off.
FsmOutput faultHoldOutput();

GripDirective gripMode(GripMode mode, double fixedForce = 0.0);
ArmDirective armStop();
ArmDirective armServo();

// How long a condition has held without interruption.
class SettleTimer {
 public:
  void reset() { elapsed_ = 0.0; }
  // Adds the period while the condition holds, restarts from 0 otherwise; true once the
  // condition has held for `required` seconds.
  bool update(bool condition, double period, double required) {
    elapsed_ = condition ? elapsed_ + period : 0.0;
    return condition && elapsed_ >= required - 1e-9;
  }
  double elapsed() const { return elapsed_; }

 private:
  double elapsed_ = 0.0;
};

// One relative arm motion at a time, identified by an id the arm echoes when it is done
// (drivers::ArmState::completedMotionId). Ids increase per tracker and survive clear(), so a
// stale completedMotionId of an earlier motion never completes a new one.
class RelativeMotionTracker {
 public:
  // Forget the current motion (on entering a state or phase that makes a new one).
  void clear();
  // A fault stopped the arm: a motion that was issued but is not done is issued again, under a
  // new id, by the next drive().
  void interrupt();
  // Marks the active motion done when the arm reports its id.
  void observe(std::uint32_t completedMotionId);
  // The directive for this tick: the active motion (issued on the first call, then repeated),
  // or Stop once done. A zero displacement or duration counts as done at once (nothing to do);
  // a non-finite one is not issued (Stop, retried next tick).
  ArmDirective drive(ArmMotionKind kind, const Eigen::Vector3d& displacement, double duration,
                     bool returnToStart, std::uint32_t completedMotionId);
  // The same with displacement = distance·unit(direction); an unusable direction (zero or not
  // finite) keeps the motion pending (Stop, retried next tick).
  ArmDirective driveAlong(ArmMotionKind kind, const Eigen::Vector3d& direction, double distance,
                          double duration, bool returnToStart, std::uint32_t completedMotionId);
  bool done() const { return done_; }
  bool issued() const { return issued_; }
  std::uint32_t activeId() const { return issued_ ? active_.motionId : 0; }

 private:
  std::uint32_t lastId_ = 0;
  ArmDirective active_;
  bool issued_ = false;
  bool done_ = false;
};

// A transition event with up to TransitionEvent::kMaxValues values (extra ones are dropped).
TransitionEvent makeEvent(double time, const char* machine, const char* from, const char* to,
                          std::uint8_t fromState, std::uint8_t toState, const char* guard,
                          std::initializer_list<GuardValue> values);

}  // namespace handover::core::fsm::detail
