// R2R giver: Init → Wait ("presented") → Release (Eq. 17) → End ("grip released") or → Wait
// (Eq. 18, abort: f_n,i and the cue, then SA) → Release (Eq. 17) …
#include "core/fsm/r2r_giver_fsm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/fsm/guards.hpp"

namespace handover::core::fsm {

const char* stateName(R2rGiverState state) {
  switch (state) {
    case R2rGiverState::Init:
      return "Init";
    case R2rGiverState::Wait:
      return "Wait";
    case R2rGiverState::Release:
      return "Release";
    case R2rGiverState::End:
      return "End";
  }
  return "unknown";
}

R2rGiverFsm::R2rGiverFsm(const ControlParameters& parameters)
    : parameters_(parameters), initialGripForce_(std::numeric_limits<double>::quiet_NaN()) {}

void R2rGiverFsm::reset() noexcept {
  state_ = R2rGiverState::Init;
  initPhase_ = R2rGiverInitPhase::Settling;
  waitPhase_ = R2rGiverWaitPhase::Ready;
  releasePhase_ = R2rGiverReleasePhase::CueEnding;
  settle_.reset();
  motionTracker_.clear();
  virtualAngle_.reset();
  initialGripForce_ = std::numeric_limits<double>::quiet_NaN();
  aborts_ = 0;
}

void R2rGiverFsm::enter(R2rGiverState next, const FsmInputs& in, FsmOutput& out, const char* guard,
                        std::initializer_list<GuardValue> values) {
  out.transition = detail::makeEvent(in.time, kMachineName, stateName(state_), stateName(next),
                                     static_cast<std::uint8_t>(state_),
                                     static_cast<std::uint8_t>(next), guard, values);
  state_ = next;
  motionTracker_.clear();
  settle_.reset();
  if (next == R2rGiverState::Wait) pullBaseline_.reset(detail::effectivePull(in));
  if (next == R2rGiverState::Release) {
    releasePhase_ = R2rGiverReleasePhase::CueEnding;
    releaseConfirm_.reset();
    loadOutsideTime_ = 0.0;
    virtualAngle_.reset();             // ϑ_g from 0 (docs/method.md §2)
    initialGripForce_ = in.gripForce;  // f_n,i: the grip the ramp starts from (docs/method.md §9.3)
  }
}

FsmOutput R2rGiverFsm::step(const FsmInputs& in) noexcept {
  if (!detail::tactileUsable(in) || !std::isfinite(in.virtualSlipVelocity)) {
    motionTracker_.interrupt();
    return detail::faultHoldOutput();
  }
  FsmOutput out;
  motionTracker_.observe(in.completedMotionId);
  evaluate(in, out);
  command(in, out);
  return out;
}

void R2rGiverFsm::evaluate(const FsmInputs& in, FsmOutput& out) {
  const ControlParameters& p = parameters_;
  const double pull = detail::effectivePull(in);
  switch (state_) {
    case R2rGiverState::Init:
      if (initPhase_ == R2rGiverInitPhase::Settling) {
        const bool quiet = in.contacts >= 2 && slipQuiet(in.slipVelocity, p.slipVelocityThreshold);
        if (settle_.update(quiet, in.period, parameters_.settleTime)) {
          initPhase_ = R2rGiverInitPhase::Presenting;
          motionTracker_.clear();
        }
      } else if (motionTracker_.done()) {
        enter(R2rGiverState::Wait, in, out, "presented", {{"f_n", in.gripForce}});
        waitPhase_ = R2rGiverWaitPhase::Ready;
      }
      break;
    case R2rGiverState::Wait:
      if (waitPhase_ == R2rGiverWaitPhase::AbortCue) {
        // The own cue pushes and pulls the object: Eq. 17 is not armed until it is over.
        if (motionTracker_.done()) {
          waitPhase_ = R2rGiverWaitPhase::Ready;
          pullBaseline_.reset(pull);
        }
      } else {
        const double cue = pullBaseline_.update(pull, in.period, p.cueBaselineTime);
        if (giverPullCueDetected(cue, p.pullThreshold)) {
          enter(R2rGiverState::Release, in, out, "Eq. 17",
                {{"f_pull,g", cue}, {"psi_p", p.pullThreshold}, {"f_n,i", in.gripForce}});
        }
      }
      break;
    case R2rGiverState::Release:
      if (releasePhase_ == R2rGiverReleasePhase::CueEnding) {
        const double cue = pullBaseline_.update(pull, in.period, p.cueBaselineTime);
        if (settle_.update(cue < p.pullThreshold, in.period, p.settleTime)) {
          releasePhase_ = R2rGiverReleasePhase::Ramping;
        }
        break;
      }
      virtualAngle_.step(in.virtualSlipVelocity, in.period);
      // Grip at 0 first → success; ϑ_g over ψ_ϑ with grip left → abort. A measured grip under the
      // contact threshold counts once it has lasted contactConfirmTime: at ≈ 0.5 N per finger and
      // a 0.2 N mean sensor error both fingers read "no contact" on some single tick of a release.
      if (!(in.gripForceReference > 0.0) ||
          releaseConfirm_.update(
              gripReleased(in.gripForce, in.gripForceReference, p.contactThreshold), in.period,
              p.contactConfirmTime)) {
        enter(R2rGiverState::End, in, out, "grip released",
              {{"f_n", in.gripForce},
               {"f_n,ref", in.gripForceReference},
               {"theta_g", virtualAngle_.angle()}});
      } else if (virtualSlipExceeded(virtualAngle_.angle(), p.virtualAngleThreshold)) {
        const double angle = virtualAngle_.angle();
        enter(R2rGiverState::Wait, in, out, "Eq. 18",
              {{"theta_g", angle}, {"psi_theta", p.virtualAngleThreshold}, {"f_n", in.gripForce}});
        waitPhase_ = R2rGiverWaitPhase::AbortCue;
        ++aborts_;
      } else if (p.giverLoadAbortTime > 0.0 && updateLoadOutsideTime(in) >= p.giverLoadAbortTime) {
        // Ours (docs/method.md §9.4): a load that is mostly a force gives Eq. 18 no twist to
        // integrate; the contracted LS it has left foresees the slip all the same.
        enter(R2rGiverState::Wait, in, out, "load outside kappa LS",
              {{"f_n", in.gripForce},
               {"f_n,min", p.closingGripForce},
               {"T_kappa", p.giverLoadAbortTime}});
        waitPhase_ = R2rGiverWaitPhase::AbortCue;
        ++aborts_;
      }
      break;
    case R2rGiverState::End:
      break;
  }
}

double R2rGiverFsm::updateLoadOutsideTime(const FsmInputs& in) {
  const bool outside = giverLoadOutsideContractedLs(in.insideContractedLimitSurface, in.gripForce,
                                                    parameters_.closingGripForce);
  loadOutsideTime_ = std::max(0.0, loadOutsideTime_ + (outside ? in.period : -in.period));
  return loadOutsideTime_;
}

void R2rGiverFsm::command(const FsmInputs& in, FsmOutput& out) {
  out.arm = detail::armStop();
  switch (state_) {
    case R2rGiverState::Init:
      out.grip = detail::gripMode(GripMode::SlippingAvoidanceDynamic);
      if (initPhase_ == R2rGiverInitPhase::Presenting) {
        out.arm = motionTracker_.drive(ArmMotionKind::Present, in.presentDisplacement,
                                       parameters_.presentDuration, false, in.completedMotionId);
      }
      break;
    case R2rGiverState::Wait:
      switch (waitPhase_) {
        case R2rGiverWaitPhase::Ready:
          out.grip = detail::gripMode(GripMode::SlippingAvoidanceDynamic);
          break;
        case R2rGiverWaitPhase::AbortCue:
          // Back to f_n,i ("keeps the grip force to the initial one"), and a forward-and-back
          // cue towards the receiver (against the retreat).
          out.grip = detail::gripMode(GripMode::FixedForce, initialGripForce_);
          out.arm = motionTracker_.driveAlong(ArmMotionKind::Cue, -in.retreatDirection,
                                              parameters_.cueDistance, parameters_.cueDuration,
                                              true, in.completedMotionId);
          break;
      }
      break;
    case R2rGiverState::Release:
      // From f_n,i, the grip when Release was entered (docs/method.md §9.3): a slip spike in the
      // tick before (the receiver's cue) may have raised the reference far above it.
      out.grip = releasePhase_ == R2rGiverReleasePhase::CueEnding
                     ? detail::gripMode(GripMode::FixedForce, initialGripForce_)
                     : detail::gripMode(GripMode::ReleaseRamp, initialGripForce_);
      break;
    case R2rGiverState::End:
      out.grip = detail::gripMode(GripMode::Open);
      break;
  }
}

}  // namespace handover::core::fsm
