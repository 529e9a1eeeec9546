// Test scaffolding for the state machines: a tick driver with synthetic inputs, an ideal arm that
// finishes relative motions after their duration, and an ideal gripper on core::GripController.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/control/grip_controller.hpp"
#include "core/fsm/handover_fsm.hpp"
#include "core/params/control_parameters.hpp"

namespace handover::core::fsm::testing {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kPeriod = 0.002;  // 500 Hz

// An arm that completes a relative motion after its duration (twice for a cue) and reports the
// id; a Stop cancels a motion in progress (like a fault stop).
class IdealArm {
 public:
  void apply(const ArmDirective& arm, double period) {
    if (arm.isRelativeMotion()) {
      if (arm.motionId != running_) {
        running_ = arm.motionId;
        remaining_ = arm.duration * (arm.returnToStart ? 2.0 : 1.0);
        ++started_;
        lastStarted_ = arm;
      }
      remaining_ -= period;
      if (remaining_ <= 1e-12 && running_ != 0) {
        completed_ = running_;
        running_ = 0;
      }
    } else if (running_ != 0) {
      running_ = 0;  // stopped before the end: never reported complete
      ++cancelled_;
    }
  }
  std::uint32_t completed() const { return completed_; }
  int started() const { return started_; }
  int cancelled() const { return cancelled_; }
  const ArmDirective& lastStarted() const { return lastStarted_; }

 private:
  std::uint32_t running_ = 0;
  std::uint32_t completed_ = 0;
  double remaining_ = 0.0;
  int started_ = 0;
  int cancelled_ = 0;
  ArmDirective lastStarted_;
};

// Drives one machine tick by tick. `in` is the synthetic estimate the test edits between ticks;
// the driver stamps time, closes the arm loop (completedMotionId) and, when `idealGripper` is on,
// the grip loop (f_n = f_n,ref = the reference of a real GripController, with f_nLS = minGrip).
template <typename Machine>
class Driver {
 public:
  explicit Driver(Machine& machine) : machine_(machine) {
    in.valid = true;
    in.period = kPeriod;
    in.visionValid = true;
    in.servoErrorNorm = 0.05;
    in.retreatDirection = Eigen::Vector3d(-1.0, 0.0, 0.0);
    in.regraspDirection = Eigen::Vector3d(0.0, 0.0, 2.0);  // not unit on purpose
  }

  FsmOutput tick() {
    in.time = time_;
    in.completedMotionId = arm.completed();
    if (idealGripper) {
      in.gripForceReference = gripper.forceReference();
      in.gripForce = gripper.forceReference();
    }
    last = machine_.step(in);
    arm.apply(last.arm, kPeriod);
    if (idealGripper) {
      GripControlInput estimates;
      estimates.minGripForce = minGrip;
      estimates.slipVelocity = std::isfinite(in.slipVelocity) ? in.slipVelocity : 0.0;
      estimates.freePivotForce = minGrip;
      estimates.valid = true;
      gripper.step(last.grip, estimates, kPeriod);
    }
    if (last.transition) events.push_back(*last.transition);
    time_ += kPeriod;
    ++ticks;
    return last;
  }

  // Ticks until the predicate holds after a tick, at most maxTicks; true if it held.
  bool tickUntil(const std::function<bool()>& done, int maxTicks) {
    for (int i = 0; i < maxTicks; ++i) {
      tick();
      if (done()) return true;
    }
    return false;
  }
  void tickFor(double seconds) {
    const int n = static_cast<int>(std::lround(seconds / kPeriod));
    for (int i = 0; i < n; ++i) tick();
  }
  int transitionsSince(std::size_t first) const { return static_cast<int>(events.size() - first); }
  double now() const { return time_; }

  FsmInputs in;
  IdealArm arm;
  GripController gripper;
  bool idealGripper = false;
  double minGrip = 2.0;  // f_nLS fed to the ideal gripper
  FsmOutput last;
  std::vector<TransitionEvent> events;
  int ticks = 0;

 private:
  Machine& machine_;
  double time_ = 0.0;
};

// Scenario steps shared by the tests: each brings a fresh machine to a given state with
// plausible inputs and returns whether it got there.

// H2R: Init → Grasp → MoveBack → Holding.
inline bool driveH2r(Driver<H2rFsm>& d, const H2rFsm& m, H2rState target) {
  d.in.contacts = 0;
  d.in.gripForce = 0.0;
  d.in.servoTrajectoryEnded = false;
  d.in.servoErrorNorm = 0.05;
  d.tickFor(0.1);
  if (target == H2rState::Init) return m.state() == H2rState::Init;
  d.in.servoTrajectoryEnded = true;
  d.in.servoErrorNorm = 0.001;
  if (!d.tickUntil([&] { return m.state() == H2rState::Grasp; }, 10)) return false;
  if (target == H2rState::Grasp) return true;
  d.in.contacts = 2;
  d.in.gripForce = 0.55;  // held for contactConfirmTime (30 ms = 15 ticks)
  if (!d.tickUntil([&] { return m.state() == H2rState::MoveBack; }, 30)) return false;
  if (target == H2rState::MoveBack) return true;
  d.in.slipVelocity = 0.0;
  d.in.gripForce = 3.0;
  return d.tickUntil([&] { return m.state() == H2rState::Holding; }, 1000);
}

// R2H: holds 2 N of weight; Init → Wait → Sharing → Release → End.
inline bool driveR2h(Driver<R2hFsm>& d, const R2hFsm& m, R2hState target) {
  d.in.contacts = 2;
  d.in.gripForce = 4.0;
  d.in.gripForceReference = 4.0;
  d.in.verticalForce = -2.0;
  d.in.pullForce = 0.0;
  d.in.slipVelocity = 0.0;
  if (target == R2hState::Init) {
    d.tick();
    return m.state() == R2hState::Init;
  }
  if (!d.tickUntil([&] { return m.state() == R2hState::Wait; }, 2000)) return false;
  if (target == R2hState::Wait) return true;
  d.in.verticalForce = -0.8;  // the human carries 60 %
  if (!d.tickUntil([&] { return m.state() == R2hState::Sharing; }, 10)) return false;
  if (target == R2hState::Sharing) return true;
  d.tickFor(0.5);             // T_arm: Eq. 16 is armed
  d.in.verticalForce = -0.3;  // the human takes the weight (its taking action lasts T_on) …
  d.tickFor(0.4);
  d.in.pullForce = 1.0;  // … and pulls
  if (!d.tickUntil([&] { return m.state() == R2hState::Release; }, 10)) return false;
  if (target == R2hState::Release) return true;
  d.in.gripForce = 0.0;
  d.in.gripForceReference = 0.0;
  return d.tickUntil([&] { return m.state() == R2hState::End; }, 10);
}

// R2R giver with the ideal gripper (f_nLS = d.minGrip): Init → Wait → Release → End.
inline bool driveGiver(Driver<R2rGiverFsm>& d, const R2rGiverFsm& m, R2rGiverState target) {
  d.idealGripper = true;
  d.in.contacts = 2;
  d.in.verticalForce = -1.0;
  d.in.pullForce = 0.0;
  d.in.slipVelocity = 0.0;
  d.in.virtualSlipVelocity = 0.0;
  d.in.presentDisplacement = Eigen::Vector3d(0.0, 0.1, 0.0);
  if (target == R2rGiverState::Init) {
    d.tick();
    return m.state() == R2rGiverState::Init;
  }
  if (!d.tickUntil([&] { return m.state() == R2rGiverState::Wait; }, 2000)) return false;
  if (target == R2rGiverState::Wait) return true;
  d.in.pullForce = 0.8;  // the receiver's cue
  if (!d.tickUntil([&] { return m.state() == R2rGiverState::Release; }, 10)) return false;
  d.in.pullForce = 0.0;  // the cue is over: the ramp starts
  if (!d.tickUntil([&] { return m.releasePhase() == R2rGiverReleasePhase::Ramping; }, 200)) {
    return false;
  }
  if (target == R2rGiverState::Release) return true;
  return d.tickUntil([&] { return m.state() == R2rGiverState::End; }, 20000);
}

// R2R receiver: Init (servo, close, secure, cue) → Wait → End, or Wait → Regrasp.
inline bool driveReceiver(Driver<R2rReceiverFsm>& d, const R2rReceiverFsm& m,
                          R2rReceiverState target) {
  d.in.contacts = 0;
  d.in.gripForce = 0.0;
  d.in.pullForce = 0.0;
  d.in.slipVelocity = 0.0;
  d.in.servoTrajectoryEnded = false;
  d.in.servoErrorNorm = 0.05;
  d.tickFor(0.05);
  if (target == R2rReceiverState::Init) return m.state() == R2rReceiverState::Init;
  d.in.servoTrajectoryEnded = true;
  d.in.servoErrorNorm = 0.001;
  d.tickFor(0.02);
  d.in.contacts = 2;
  d.in.gripForce = 0.6;
  // Unloading, Securing (T_share, 20 s by default) and the cue.
  if (!d.tickUntil([&] { return m.state() == R2rReceiverState::Wait; }, 15000)) return false;
  if (target == R2rReceiverState::Wait) return true;
  if (target == R2rReceiverState::Regrasp) {
    d.in.pullForce = -0.9;  // the giver's abort cue
    const bool ok = d.tickUntil([&] { return m.state() == R2rReceiverState::Regrasp; }, 10);
    d.in.pullForce = 0.0;
    return ok;
  }
  d.in.slipVelocity = 0.2;  // the full load arrives
  return d.tickUntil([&] { return m.state() == R2rReceiverState::End; }, 10);
}

inline bool labelIs(const TransitionEvent& e, const char* from, const char* to, const char* guard) {
  return std::string(e.from) == from && std::string(e.to) == to && std::string(e.guard) == guard;
}

}  // namespace handover::core::fsm::testing
