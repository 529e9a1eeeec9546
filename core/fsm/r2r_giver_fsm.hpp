// The R2R giver state machine (paper §3.3, docs/method.md §5 and §9.3, Figure 4 bottom): hold in
// SA, present, wait in SA (the grip follows the load once the receiver shares it); on the
// receiver's pull cue (Eq. 17) record f_n,i and ramp the grip down, watching the virtual sliding
// angle ϑ_g (Eq. 18): grip at 0 first → End; ϑ_g over ψ_ϑ first → abort: back to f_n,i while the
// abort cue runs, then SA again in Wait while the receiver regrasps.
#pragma once

#include <cstdint>

#include "core/estimation/slip_observer.hpp"
#include "core/fsm/fsm_support.hpp"
#include "core/fsm/fsm_types.hpp"
#include "core/fsm/handover_machine.hpp"
#include "core/params/control_parameters.hpp"

namespace handover::core::fsm {

enum class R2rGiverState : std::uint8_t {
  Init,     // SA dynamic; present the object once the grasp is stable
  Wait,     // SA dynamic; wait for the receiver's cue (Eq. 17)
  Release,  // f_n,i = the grip on entry; once the cue is over, the release ramp at 0.3 N/s and
            // ϑ_g = ∫ω_g dt from 0 (see R2rGiverReleasePhase)
  End,      // fully released (gripper open)
};

enum class R2rGiverInitPhase : std::uint8_t {
  Settling,    // SA until the load is stable for settleTime
  Presenting,  // relative motion by FsmInputs::presentDisplacement (zero: none)
};

enum class R2rGiverWaitPhase : std::uint8_t {
  Ready,     // SA dynamic, Eq. 17 armed (from Init, and after an abort cue)
  AbortCue,  // after Eq. 18: grip back to f_n,i (FixedForce) and the forward-and-back cue to the
             // receiver; Eq. 17 not armed; then Ready (docs/method.md §9.3)
};

enum class R2rGiverReleasePhase : std::uint8_t {
  CueEnding,  // grip held at f_n,i while the receiver's cue returns: its pull is the receiver's
              // message, not a load to foresee a slip from (paper §4.3: cue at t = 27 s, ramp
              // from t = 30 s). Over once f_pull,g − baseline < ψ_p for settleTime
  Ramping,    // the release ramp from f_n,i, ϑ_g integrated (Eq. 18)
};

const char* stateName(R2rGiverState state);

// ϑ_g is integrated here from FsmInputs::virtualSlipVelocity (ω_g) with core::SlipAngleIntegrator,
// on the good ticks of Release only, and reset when Release is entered.
class R2rGiverFsm final : public HandoverMachine {
 public:
  static constexpr const char* kMachineName = "R2R giver";

  explicit R2rGiverFsm(const ControlParameters& parameters = {});

  void setParameters(const ControlParameters& parameters) noexcept override {
    parameters_ = parameters;
  }
  const ControlParameters& parameters() const { return parameters_; }

  void reset() noexcept override;
  FsmOutput step(const FsmInputs& in) noexcept override;

  R2rGiverState state() const { return state_; }
  R2rGiverInitPhase initPhase() const { return initPhase_; }
  R2rGiverReleasePhase releasePhase() const { return releasePhase_; }
  R2rGiverWaitPhase waitPhase() const { return waitPhase_; }
  bool finished() const noexcept override { return state_ == R2rGiverState::End; }
  const char* machineName() const noexcept override { return kMachineName; }
  std::uint8_t stateValue() const noexcept override { return static_cast<std::uint8_t>(state_); }

  // f_n,i (N): the grip when Release was last entered; NaN before the first Release.
  double initialGripForce() const { return initialGripForce_; }
  double virtualAngle() const { return virtualAngle_.angle(); }  // ϑ_g (rad)
  int aborts() const { return aborts_; }                         // Eq. 18 aborts so far
  std::uint32_t activeMotionId() const { return motionTracker_.activeId(); }

 private:
  void evaluate(const FsmInputs& in, FsmOutput& out);
  void command(const FsmInputs& in, FsmOutput& out);
  // The net time of the load outside the κ·μ LS above f_n,min, this tick included (ours).
  double updateLoadOutsideTime(const FsmInputs& in);
  void enter(R2rGiverState next, const FsmInputs& in, FsmOutput& out, const char* guard,
             std::initializer_list<GuardValue> values);

  ControlParameters parameters_;
  R2rGiverState state_ = R2rGiverState::Init;
  R2rGiverInitPhase initPhase_ = R2rGiverInitPhase::Settling;
  R2rGiverWaitPhase waitPhase_ = R2rGiverWaitPhase::Ready;
  R2rGiverReleasePhase releasePhase_ = R2rGiverReleasePhase::CueEnding;
  detail::SettleTimer settle_;
  detail::SettleTimer releaseConfirm_;  // measured grip under the contact threshold, how long
  // s the load has been outside the κ·μ LS above f_n,min more than inside it (ours): a net time,
  // so that the sensor noise flickering the load across the LS's edge does not restart it.
  double loadOutsideTime_ = 0.0;
  detail::RelativeMotionTracker motionTracker_;
  SlipAngleIntegrator virtualAngle_;   // ϑ_g (Eq. 18)
  detail::PullBaseline pullBaseline_;  // Eq. 17 compares f_pull,g − baseline with ψ_p
  double initialGripForce_;            // f_n,i
  int aborts_ = 0;
};

}  // namespace handover::core::fsm
