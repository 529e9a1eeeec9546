// Small building blocks the four state machines share: the fault checks of a tick, a settle
// timer ("load stable"), the tracker of relative arm motions by id, and the event builder.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <initializer_list>

#include "core/fsm/fsm_types.hpp"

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
// Comply: move along `direction` (normalised) at `speed` m/s (negative: against it), at most
// kMaxComplySpeed; Stop when the direction is unusable or the speed not finite.
inline constexpr double kMaxComplySpeed = 0.005;  // m/s
ArmDirective armComply(const Eigen::Vector3d& direction, double speed);

// How long a condition has held without interruption (or with gaps of at most maxGap).
class SettleTimer {
 public:
  void reset() {
    elapsed_ = 0.0;
    gap_ = 0.0;
  }
  // Adds the period while the condition holds; once it fails for longer than maxGap, restarts
  // from 0 (maxGap 0: at the first failing tick). A gap up to maxGap — sensor noise around a
  // threshold — freezes the time and never counts, so a condition never seems to last longer than
  // it did. True once the condition has held for `required` seconds (and holds now).
  bool update(bool condition, double period, double required, double maxGap = 0.0) {
    if (condition) {
      elapsed_ += period;
      gap_ = 0.0;
    } else {
      gap_ += period;
      if (maxGap <= 0.0 || gap_ > maxGap) elapsed_ = 0.0;
    }
    return condition && elapsed_ >= required - 1e-9;
  }
  double elapsed() const { return elapsed_; }

 private:
  double elapsed_ = 0.0;
  double gap_ = 0.0;
};

// The load along y_pull the R2R cue guards (Eqs. 17, 19, 20) compare with ±ψ_p, measured from
// the load the robot already counteracts (ours, not the paper's: its guards are absolute). A grasp,
// a regrasp slide or a cue's return leaves a preload between two stiff grasps (sliding at 1 N
// leaves ≈ μ·f_n); a cue is a fast change on top of it. The baseline is reset to the measured
// f_pull when the robot starts listening and then follows it with a first-order lag of
// timeConstant, so slow changes (the load moving between the grasps during a release) are not cues.
// timeConstant ≤ 0: no baseline, the paper's absolute guards.
class PullBaseline {
 public:
  void reset(double pull) { baseline_ = pull; }
  // f_pull − baseline for this tick's guards; then the baseline moves towards f_pull.
  double update(double pull, double period, double timeConstant) {
    if (!(timeConstant > 0.0)) return pull;
    const double deviation = pull - baseline_;
    // Only a finite pull of a size a load can have moves the baseline (so nothing poisons it).
    if (std::isfinite(deviation) && std::abs(pull) <= 1e6 && std::isfinite(period) &&
        period > 0.0) {
      baseline_ += deviation * period / (timeConstant + period);
    }
    return deviation;
  }

 private:
  double baseline_ = 0.0;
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
