// The R2R receiver state machine (paper §3.3, docs/method.md §5, Figure 4 bottom): servo to the
// grasp, grasp in SA and send the backward-and-forward cue; then either the giver's abort cue (Eq.
// 19) → Regrasp 2.5 cm towards the centre of gravity, or the full load arrives (Eq. 20) → End.
#pragma once

#include <cstdint>

#include "core/fsm/fsm_support.hpp"
#include "core/fsm/fsm_types.hpp"
#include "core/fsm/handover_machine.hpp"
#include "core/params/control_parameters.hpp"

namespace handover::core::fsm {

enum class R2rReceiverState : std::uint8_t {
  Init,     // servo, close, secure in SA, cue (see R2rReceiverInitPhase)
  Wait,     // SA dynamic; Eq. 19 → Regrasp, Eq. 20 → End
  Regrasp,  // controlled sliding at the sliding force while the arm slides regraspDistance
  End,      // the receiver holds the full load (SA dynamic)
};

enum class R2rReceiverInitPhase : std::uint8_t {
  Servoing,   // visual servo, gripper open; "grasp reached" → Closing
  Closing,    // close at the minimum grip force, servo on; contact → Unloading
  Unloading,  // SA dynamic; the arm follows f_pull (velocity −k_u·f_pull along retreatDirection)
              // until |f_pull| < ψ_p/2 for settleTime or unloadTime has passed → Securing
  Securing,   // servo off, SA dynamic until the load is stable for settleTime
  Cue,        // SA dynamic, backward-and-forward cue to the giver; done → Wait
};

const char* stateName(R2rReceiverState state);

// After Regrasp, Init restarts at Unloading (the fingers already hold the object at the new place;
// the slide leaves a preload of about μ·f_n between the grasps).
class R2rReceiverFsm final : public HandoverMachine {
 public:
  static constexpr const char* kMachineName = "R2R receiver";

  explicit R2rReceiverFsm(const ControlParameters& parameters = {});

  void setParameters(const ControlParameters& parameters) noexcept override {
    parameters_ = parameters;
  }
  const ControlParameters& parameters() const { return parameters_; }

  void reset() noexcept override;
  FsmOutput step(const FsmInputs& in) noexcept override;

  R2rReceiverState state() const { return state_; }
  R2rReceiverInitPhase initPhase() const { return initPhase_; }
  bool finished() const noexcept override { return state_ == R2rReceiverState::End; }
  const char* machineName() const noexcept override { return kMachineName; }
  std::uint8_t stateValue() const noexcept override { return static_cast<std::uint8_t>(state_); }
  bool cameraServoing() const noexcept override {
    return state_ == R2rReceiverState::Init && (initPhase_ == R2rReceiverInitPhase::Servoing ||
                                                initPhase_ == R2rReceiverInitPhase::Closing);
  }
  bool closing() const noexcept override {
    return state_ == R2rReceiverState::Init && initPhase_ == R2rReceiverInitPhase::Closing;
  }
  const char* waitingStateName() const noexcept override {
    return closing() ? "R2R receiver Init (closing)" : nullptr;
  }

  int regrasps() const { return regrasps_; }
  std::uint32_t activeMotionId() const { return motionTracker_.activeId(); }

 private:
  void evaluate(const FsmInputs& in, FsmOutput& out);
  void command(const FsmInputs& in, FsmOutput& out);
  void enter(R2rReceiverState next, const FsmInputs& in, FsmOutput& out, const char* guard,
             std::initializer_list<GuardValue> values);
  void enterInitPhase(R2rReceiverInitPhase phase);
  // Comply at −k_u·f_pull along the retreat direction (Unloading, Wait); Stop when k_u is 0.
  ArmDirective unloadMotion(const FsmInputs& in) const;

  ControlParameters parameters_;
  R2rReceiverState state_ = R2rReceiverState::Init;
  R2rReceiverInitPhase initPhase_ = R2rReceiverInitPhase::Servoing;
  detail::SettleTimer settle_;
  detail::SettleTimer contact_;      // the grasp contact held for contactConfirmTime
  detail::SettleTimer shareTimer_;   // time in Securing, for shareTime
  detail::SettleTimer unloadTimer_;  // time in Unloading, for unloadTime
  detail::RelativeMotionTracker motionTracker_;
  detail::PullBaseline pullBaseline_;  // Eqs. 19, 20 compare f_pull,r − baseline with −ψ_p
  int regrasps_ = 0;
};

}  // namespace handover::core::fsm
