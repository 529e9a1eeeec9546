// The H2R state machine (paper §3.1, docs/method.md §5, Figure 4 top left): the robot receives an
// object from a human — visual servo to the grasp, close, slipping avoidance, move back as the
// haptic cue.
#pragma once

#include <cstdint>

#include "core/fsm/fsm_support.hpp"
#include "core/fsm/fsm_types.hpp"
#include "core/fsm/handover_machine.hpp"
#include "core/params/control_parameters.hpp"

namespace handover::core::fsm {

enum class H2rState : std::uint8_t {
  Init,      // visual servo towards the target grasp; gripper open
  Grasp,     // close the fingers (servo still on) until contact at the minimum grip force
  MoveBack,  // servo off, SA dynamic, short move away from the giver (haptic cue)
  Holding,   // end: the robot carries the object (SA dynamic)
};

const char* stateName(H2rState state);

// k_cue's floor (ours): k_cue·f_nLS of the load felt when the MoveBack cue begins, kept through
// the giver's hand-off — until the carried load −f_z^w has risen by Δ_h (for the contact confirm
// time) over the most it carried while the MoveBack moved (the move's own couple changes it by up
// to ≈ 0.4 N), and T_h more have passed; or T_w after the cue, whichever comes first. It outlives
// the MoveBack: docs/method.md §5's "load stable" (|ω| < ψ_ω) holds while the giver's hand keeps
// the object still, so Holding can come before the giver lets go.
class CueGripFloor {
 public:
  void clear() { *this = CueGripFloor{}; }
  void start(double floor, double carriedLoad);
  // One tick (moving: the MoveBack motion is not done yet): the floor, 0 when off or over.
  double update(double carriedLoad, bool moving, double period,
                const ControlParameters& parameters);

 private:
  double floor_ = 0.0;         // N
  double baseLoad_ = 0.0;      // N, the most −f_z^w while the MoveBack moved
  double sinceCue_ = 0.0;      // s
  double sinceHandOff_ = 0.0;  // s
  bool handOffFelt_ = false;
  detail::SettleTimer rise_;  // −f_z^w over baseLoad_ by Δ_h, held for the contact confirm time
};

class H2rFsm final : public HandoverMachine {
 public:
  static constexpr const char* kMachineName = "H2R";

  explicit H2rFsm(const ControlParameters& parameters = {});

  // New thresholds take effect at the next step() (the runtime swaps snapshots between ticks).
  void setParameters(const ControlParameters& parameters) noexcept override {
    parameters_ = parameters;
  }
  const ControlParameters& parameters() const { return parameters_; }

  void reset() noexcept override;
  // One tick: guards on the tick's estimates, then the directive of the (possibly new) state.
  FsmOutput step(const FsmInputs& in) noexcept override;

  H2rState state() const { return state_; }
  bool finished() const noexcept override { return state_ == H2rState::Holding; }
  const char* machineName() const noexcept override { return kMachineName; }
  std::uint8_t stateValue() const noexcept override { return static_cast<std::uint8_t>(state_); }
  bool cameraServoing() const noexcept override {
    return state_ == H2rState::Init || state_ == H2rState::Grasp;
  }
  bool closing() const noexcept override { return state_ == H2rState::Grasp; }
  const char* waitingStateName() const noexcept override {
    return state_ == H2rState::Grasp      ? "H2R Grasp"
           : state_ == H2rState::MoveBack ? "H2R MoveBack"
                                          : nullptr;
  }

  std::uint32_t moveBackMotionId() const { return moveBack_.activeId(); }

 private:
  void evaluate(const FsmInputs& in, FsmOutput& out);
  void command(const FsmInputs& in, FsmOutput& out);
  void enter(H2rState next, const FsmInputs& in, FsmOutput& out, const char* guard,
             std::initializer_list<GuardValue> values);

  ControlParameters parameters_;
  H2rState state_ = H2rState::Init;
  detail::RelativeMotionTracker moveBack_;
  CueGripFloor cueFloor_;
  detail::SettleTimer settle_;
  detail::SettleTimer contact_;  // the grasp contact held for contactConfirmTime
};

}  // namespace handover::core::fsm
