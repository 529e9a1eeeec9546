// R2H: Init → Wait ("weight acquired") → Sharing (Eq. 14) ⇄ Wait (Eq. 15); Sharing → Release
// (Eq. 16) → End ("grip released"). Eq. 16 is evaluated only in Sharing.
#include "core/fsm/r2h_fsm.hpp"

#include <limits>

#include "core/fsm/guards.hpp"

namespace handover::core::fsm {

const char* stateName(R2hState state) {
  switch (state) {
    case R2hState::Init:
      return "Init";
    case R2hState::Wait:
      return "Wait";
    case R2hState::Sharing:
      return "Sharing";
    case R2hState::Release:
      return "Release";
    case R2hState::End:
      return "End";
  }
  return "unknown";
}

R2hFsm::R2hFsm(const ControlParameters& parameters)
    : parameters_(parameters), initialVerticalForce_(std::numeric_limits<double>::quiet_NaN()) {}

void R2hFsm::reset() noexcept {
  state_ = R2hState::Init;
  initPhase_ = R2hInitPhase::Pivoting;
  phaseTime_ = 0.0;
  restartWeighing();
  weighingRestarts_ = 0;
  longestInitPhaseTime_ = 0.0;
  longestInitPhasePivoting_ = false;
  initialVerticalForce_ = std::numeric_limits<double>::quiet_NaN();
}

void R2hFsm::restartWeighing() {
  settle_.reset();
  weightSum_ = 0.0;
  weightSamples_ = 0;
}

void R2hFsm::enter(R2hState next, const FsmInputs& in, FsmOutput& out, const char* guard,
                   std::initializer_list<GuardValue> values) {
  out.transition = detail::makeEvent(in.time, kMachineName, stateName(state_), stateName(next),
                                     static_cast<std::uint8_t>(state_),
                                     static_cast<std::uint8_t>(next), guard, values);
  state_ = next;
  sharingTimer_.reset();
  releaseCueTimer_.reset();
  onsetTimer_.reset();
}

FsmOutput R2hFsm::step(const FsmInputs& in) noexcept {
  if (!detail::tactileUsable(in)) return detail::faultHoldOutput();
  FsmOutput out;
  evaluate(in, out);
  command(out);
  return out;
}

void R2hFsm::evaluate(const FsmInputs& in, FsmOutput& out) {
  const ControlParameters& p = parameters_;
  const double pull = detail::effectivePull(in);
  switch (state_) {
    case R2hState::Init: {
      phaseTime_ += in.period;
      if (phaseTime_ > longestInitPhaseTime_) {
        longestInitPhaseTime_ = phaseTime_;
        longestInitPhasePivoting_ = initPhase_ == R2hInitPhase::Pivoting;
      }
      // Stable load: both fingers hold the object and it does not rotate in them.
      const bool quiet = in.contacts >= 2 && slipQuiet(in.slipVelocity, p.slipVelocityThreshold);
      if (initPhase_ == R2hInitPhase::Pivoting) {
        const bool settled = settle_.update(quiet, in.period, parameters_.settleTime);
        if (phaseTime_ >= parameters_.pivotMinDuration && settled) {
          initPhase_ = R2hInitPhase::Weighing;
          phaseTime_ = 0.0;
          restartWeighing();
        }
        break;
      }
      if (!quiet) {
        if (weightSamples_ > 0) ++weighingRestarts_;
        restartWeighing();
        break;
      }
      weightSum_ += in.verticalForce;
      ++weightSamples_;
      if (settle_.update(quiet, in.period, parameters_.settleTime)) {
        const double weight = weightSum_ / weightSamples_;
        // The robot must feel a weight above the force noise, or Eqs. 14–15 mean nothing.
        if (weight < -p.forceNoise) {
          initialVerticalForce_ = weight;
          enter(R2hState::Wait, in, out, "weight acquired",
                {{"f_z,i^w", weight}, {"omega", in.slipVelocity}});
        } else {
          restartWeighing();
        }
      }
      break;
    }
    case R2hState::Wait:
      if (loadSharingStarted(in.verticalForce, initialVerticalForce_, p.shareRatio)) {
        enter(R2hState::Sharing, in, out, "Eq. 14",
              {{"f_z^w", in.verticalForce},
               {"f_z,i^w", initialVerticalForce_},
               {"nu_s*f_z,i^w", p.shareRatio * initialVerticalForce_}});
      }
      break;
    case R2hState::Sharing:
      // Withdrawal first: with the weight back on the robot a pull must not release.
      if (loadSharingWithdrawn(in.verticalForce, initialVerticalForce_, p.withdrawRatio)) {
        enter(R2hState::Wait, in, out, "Eq. 15",
              {{"f_z^w", in.verticalForce},
               {"f_z,i^w", initialVerticalForce_},
               {"nu_w*f_z,i^w", p.withdrawRatio * initialVerticalForce_}});
      } else {
        // Eq. 16 is armed once the partner has shared for releaseArmTime (a bump that lifts the
        // object enters Sharing by Eq. 14 but is over before), and must hold for releaseCueTime.
        const bool armed = sharingTimer_.update(true, in.period, p.releaseArmTime);
        const bool cue =
            releaseCueDetected(in.verticalForce, pull, p.liftThreshold, p.pullThreshold);
        // And the partner's taking action must have lasted releaseOnsetTime: a bump by another
        // hand is over within 0.3 s, while a partner who takes the object first takes its weight,
        // so the action starts well before Eq. 16 holds. Dips shorter than two guard-filter time
        // constants are the noise of the filtered forces, not the end of the action.
        const bool taking = partnerTakingAction(in.verticalForce, initialVerticalForce_, pull,
                                                p.shareRatio, p.pullThreshold);
        const bool lasted =
            onsetTimer_.update(taking, in.period, p.releaseOnsetTime, 2.0 * p.guardFilterTime);
        if (releaseCueTimer_.update(armed && cue && lasted, in.period, p.releaseCueTime)) {
          enter(R2hState::Release, in, out, "Eq. 16",
                {{"f_z^w", in.verticalForce}, {"f_pull", pull}});
        }
      }
      break;
    case R2hState::Release:
      if (gripReleased(in.gripForce, in.gripForceReference, p.contactThreshold)) {
        enter(R2hState::End, in, out, "grip released",
              {{"f_n", in.gripForce}, {"f_n,ref", in.gripForceReference}});
      }
      break;
    case R2hState::End:
      break;
  }
}

void R2hFsm::command(FsmOutput& out) const {
  out.arm = detail::armStop();
  switch (state_) {
    case R2hState::Init:
      out.grip = detail::gripMode(initPhase_ == R2hInitPhase::Pivoting
                                      ? GripMode::Pivoting
                                      : GripMode::SlippingAvoidanceDynamic);
      break;
    case R2hState::Wait:
      out.grip = detail::gripMode(GripMode::SlippingAvoidanceDynamic);
      break;
    case R2hState::Sharing:
      out.grip = detail::gripMode(GripMode::SlippingAvoidanceStatic);
      break;
    case R2hState::Release:
    case R2hState::End:
      out.grip = detail::gripMode(GripMode::Open);
      break;
  }
}

}  // namespace handover::core::fsm
