// The R2H state machine (paper §3.2, docs/method.md §5, Figure 4 top right): the robot gives an
// object to a human — pivot to vertical, weigh, wait for load sharing (Eq. 14), release on the pull
// (Eq. 16).
#pragma once

#include <cstdint>

#include "core/fsm/fsm_support.hpp"
#include "core/fsm/fsm_types.hpp"
#include "core/fsm/handover_machine.hpp"
#include "core/params/control_parameters.hpp"

namespace handover::core::fsm {

enum class R2hState : std::uint8_t {
  Init,     // pivoting to present the object vertical, then SA dynamic; capture f_z,i^w
  Wait,     // SA dynamic (rejects disturbances); Eq. 14 → Sharing
  Sharing,  // SA static (no vibration felt); Eq. 15 → Wait, Eq. 16 → Release
  Release,  // open the gripper; grip released → End
  End,      // the human has the object (gripper open)
};

// The two phases of Init (not states of Figure 4).
enum class R2hInitPhase : std::uint8_t {
  Pivoting,  // Eq. 13 for at least pivotMinDuration, until the load is stable
  Weighing,  // SA dynamic; f_z,i^w = mean f_z^w over settleTime of stable load
};

const char* stateName(R2hState state);

class R2hFsm final : public HandoverMachine {
 public:
  static constexpr const char* kMachineName = "R2H";

  explicit R2hFsm(const ControlParameters& parameters = {});

  void setParameters(const ControlParameters& parameters) noexcept override {
    parameters_ = parameters;
  }
  const ControlParameters& parameters() const { return parameters_; }

  void reset() noexcept override;
  FsmOutput step(const FsmInputs& in) noexcept override;

  R2hState state() const { return state_; }
  R2hInitPhase initPhase() const { return initPhase_; }
  bool finished() const noexcept override { return state_ == R2hState::End; }
  const char* machineName() const noexcept override { return kMachineName; }
  std::uint8_t stateValue() const noexcept override { return static_cast<std::uint8_t>(state_); }

  // f_z,i^w captured at the end of Init (N, negative); NaN before.
  double initialVerticalForce() const { return initialVerticalForce_; }
  // The longest Init phase since reset (s) and whether it was Pivoting, and how often Weighing
  // started again because the load was not quiet (|ω| ≥ ψ_ω): a noisy slip estimate keeps R2H in
  // Init, which the task reports.
  double longestInitPhaseTime() const { return longestInitPhaseTime_; }
  bool longestInitPhaseWasPivoting() const { return longestInitPhasePivoting_; }
  int weighingRestarts() const { return weighingRestarts_; }

 private:
  void evaluate(const FsmInputs& in, FsmOutput& out);
  void command(FsmOutput& out) const;
  void enter(R2hState next, const FsmInputs& in, FsmOutput& out, const char* guard,
             std::initializer_list<GuardValue> values);
  void restartWeighing();

  ControlParameters parameters_;
  R2hState state_ = R2hState::Init;
  R2hInitPhase initPhase_ = R2hInitPhase::Pivoting;
  double phaseTime_ = 0.0;  // s in the current Init phase
  detail::SettleTimer settle_;
  detail::SettleTimer sharingTimer_;     // time in Sharing, for releaseArmTime
  detail::SettleTimer releaseCueTimer_;  // Eq. 16 held (while armed), for releaseCueTime
  detail::SettleTimer onsetTimer_;       // the partner's taking action, for releaseOnsetTime
  double weightSum_ = 0.0;               // Σ f_z^w over the current stable window
  int weightSamples_ = 0;
  int weighingRestarts_ = 0;
  double longestInitPhaseTime_ = 0.0;
  bool longestInitPhasePivoting_ = false;
  double initialVerticalForce_;  // f_z,i^w
};

}  // namespace handover::core::fsm
