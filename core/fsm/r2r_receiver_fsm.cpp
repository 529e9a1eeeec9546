// R2R receiver: Init → Wait ("cue sent") → Regrasp (Eq. 19) → Init ("regrasp done") …, or
// Wait → End (Eq. 20).
#include "core/fsm/r2r_receiver_fsm.hpp"

#include <algorithm>
#include <cmath>

#include "core/fsm/guards.hpp"

namespace handover::core::fsm {

const char* stateName(R2rReceiverState state) {
  switch (state) {
    case R2rReceiverState::Init:
      return "Init";
    case R2rReceiverState::Wait:
      return "Wait";
    case R2rReceiverState::Regrasp:
      return "Regrasp";
    case R2rReceiverState::End:
      return "End";
  }
  return "unknown";
}

R2rReceiverFsm::R2rReceiverFsm(const ControlParameters& parameters) : parameters_(parameters) {}

void R2rReceiverFsm::reset() noexcept {
  state_ = R2rReceiverState::Init;
  enterInitPhase(R2rReceiverInitPhase::Servoing);
  regrasps_ = 0;
}

void R2rReceiverFsm::enterInitPhase(R2rReceiverInitPhase phase) {
  initPhase_ = phase;
  settle_.reset();
  shareTimer_.reset();
  unloadTimer_.reset();
  contact_.reset();
  motionTracker_.clear();
}

void R2rReceiverFsm::enter(R2rReceiverState next, const FsmInputs& in, FsmOutput& out,
                           const char* guard, std::initializer_list<GuardValue> values) {
  out.transition = detail::makeEvent(in.time, kMachineName, stateName(state_), stateName(next),
                                     static_cast<std::uint8_t>(state_),
                                     static_cast<std::uint8_t>(next), guard, values);
  state_ = next;
  settle_.reset();
  contact_.reset();
  motionTracker_.clear();
  if (next == R2rReceiverState::Wait) pullBaseline_.reset(detail::effectivePull(in));
}

FsmOutput R2rReceiverFsm::step(const FsmInputs& in) noexcept {
  if (!detail::tactileUsable(in)) {
    motionTracker_.interrupt();
    return detail::faultHoldOutput();
  }
  const bool servoing =
      state_ == R2rReceiverState::Init &&
      (initPhase_ == R2rReceiverInitPhase::Servoing || initPhase_ == R2rReceiverInitPhase::Closing);
  if (servoing && !detail::visionUsable(in)) {
    // Object lost: stop, do not close (while closing, freeze the reference at the measured force).
    FsmOutput out = detail::faultHoldOutput();
    if (initPhase_ == R2rReceiverInitPhase::Closing) {
      out.grip = detail::gripMode(GripMode::FixedForce,
                                  std::clamp(in.gripForce, 0.0, parameters_.closingGripForce));
    }
    return out;
  }
  FsmOutput out;
  motionTracker_.observe(in.completedMotionId);
  evaluate(in, out);
  command(in, out);
  return out;
}

void R2rReceiverFsm::evaluate(const FsmInputs& in, FsmOutput& out) {
  const ControlParameters& p = parameters_;
  const double pull = detail::effectivePull(in);
  switch (state_) {
    case R2rReceiverState::Init:
      switch (initPhase_) {
        case R2rReceiverInitPhase::Servoing:
          if (graspPoseReached(in.servoTrajectoryEnded, in.servoErrorNorm, p.servoTolerance)) {
            enterInitPhase(R2rReceiverInitPhase::Closing);
          }
          break;
        case R2rReceiverInitPhase::Closing:
          if (contact_.update(graspContactEstablished(
                                  in.contacts, in.gripForce,
                                  graspContactForce(p.contactForceRatio, p.closingGripForce)),
                              in.period, parameters_.contactConfirmTime)) {
            enterInitPhase(R2rReceiverInitPhase::Unloading);
          }
          break;
        case R2rReceiverInitPhase::Unloading: {
          const bool unloaded = std::abs(pull) < 0.5 * p.pullThreshold;
          const bool timedOut = unloadTimer_.update(true, in.period, p.unloadTime);
          if (settle_.update(unloaded, in.period, p.settleTime) || timedOut ||
              !(p.unloadGain > 0.0)) {
            enterInitPhase(R2rReceiverInitPhase::Securing);
          }
          break;
        }
        case R2rReceiverInitPhase::Securing: {
          const bool quiet =
              in.contacts >= 2 && slipQuiet(in.slipVelocity, p.slipVelocityThreshold);
          const bool settled = settle_.update(quiet, in.period, parameters_.settleTime);
          const bool shared = shareTimer_.update(true, in.period, parameters_.shareTime);
          if (settled && shared) enterInitPhase(R2rReceiverInitPhase::Cue);
          break;
        }
        case R2rReceiverInitPhase::Cue:
          if (motionTracker_.done()) {
            enter(R2rReceiverState::Wait, in, out, "cue sent",
                  {{"f_n", in.gripForce}, {"f_pull,r", pull}});
          }
          break;
      }
      break;
    case R2rReceiverState::Wait: {
      const double cue = pullBaseline_.update(pull, in.period, p.cueBaselineTime);
      if (receiverAbortCueDetected(cue, p.pullThreshold)) {
        enter(R2rReceiverState::Regrasp, in, out, "Eq. 19",
              {{"f_pull,r", cue}, {"psi_p", p.pullThreshold}});
        ++regrasps_;
      } else if (fullLoadArrived(cue, in.slipVelocity, p.pullThreshold, p.slipVelocityThreshold)) {
        enter(R2rReceiverState::End, in, out, "Eq. 20",
              {{"f_pull,r", cue},
               {"omega_r", in.slipVelocity},
               {"psi_omega", p.slipVelocityThreshold}});
      }
      break;
    }
    case R2rReceiverState::Regrasp:
      if (motionTracker_.done()) {
        enter(R2rReceiverState::Init, in, out, "regrasp done",
              {{"f_n", in.gripForce}, {"distance", p.regraspDistance}});
        enterInitPhase(R2rReceiverInitPhase::Unloading);  // then SA: unload, secure, cue again
      }
      break;
    case R2rReceiverState::End:
      break;
  }
}

ArmDirective R2rReceiverFsm::unloadMotion(const FsmInputs& in) const {
  // Pushed in (f_pull < 0) → away from the giver; pulled out → towards it.
  if (!(parameters_.unloadGain > 0.0)) return detail::armStop();
  return detail::armComply(in.retreatDirection,
                           -parameters_.unloadGain * detail::effectivePull(in));
}

void R2rReceiverFsm::command(const FsmInputs& in, FsmOutput& out) {
  out.arm = detail::armStop();
  switch (state_) {
    case R2rReceiverState::Init:
      switch (initPhase_) {
        case R2rReceiverInitPhase::Servoing:
          out.grip = detail::gripMode(GripMode::Open);
          out.arm = detail::armServo();
          out.servoEnabled = true;
          break;
        case R2rReceiverInitPhase::Closing:
          out.grip = detail::gripMode(GripMode::FixedForce, parameters_.closingGripForce);
          out.arm = detail::armServo();
          out.servoEnabled = true;
          break;
        case R2rReceiverInitPhase::Unloading:
          out.grip = detail::gripMode(GripMode::SlippingAvoidanceDynamic);
          out.arm = unloadMotion(in);
          break;
        case R2rReceiverInitPhase::Securing:
          out.grip = detail::gripMode(GripMode::SlippingAvoidanceDynamic);
          break;
        case R2rReceiverInitPhase::Cue:
          // Backward (pulls the object out of the giver's fingers) and forward again.
          out.grip = detail::gripMode(GripMode::SlippingAvoidanceDynamic);
          out.arm = motionTracker_.driveAlong(ArmMotionKind::Cue, in.retreatDirection,
                                              parameters_.cueDistance, parameters_.cueDuration,
                                              true, in.completedMotionId);
          break;
      }
      break;
    case R2rReceiverState::Wait:
      // Keeps letting go of the preload its cue's return leaves (friction hysteresis in the
      // pads): slow against a cue (k_u·3 N moves ≈ 0.2 mm in a 0.2 s abort cue).
      out.grip = detail::gripMode(GripMode::SlippingAvoidanceDynamic);
      out.arm = unloadMotion(in);
      break;
    case R2rReceiverState::End:
      out.grip = detail::gripMode(GripMode::SlippingAvoidanceDynamic);
      break;
    case R2rReceiverState::Regrasp:
      // The fingers slide along the object at the sliding force (1 N) towards its CoG.
      out.grip = detail::gripMode(GripMode::ControlledSliding);
      out.arm = motionTracker_.driveAlong(ArmMotionKind::Regrasp, in.regraspDirection,
                                          parameters_.regraspDistance, parameters_.regraspDuration,
                                          false, in.completedMotionId);
      break;
  }
}

}  // namespace handover::core::fsm
