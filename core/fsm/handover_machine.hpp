// What every handover state machine of docs/method.md §5 offers the controller that runs it, so
// that the controller asks its one active machine instead of switching over the four (H2R, R2H, R2R
// giver and receiver implement it). Every call is allocation-free.
#pragma once

#include <cstdint>

#include "core/fsm/fsm_types.hpp"
#include "core/params/control_parameters.hpp"

namespace handover::core::fsm {

class HandoverMachine {
 public:
  virtual ~HandoverMachine() = default;

  virtual const char* machineName() const noexcept = 0;  // "H2R", "R2H", "R2R giver" …
  // New thresholds take effect at the next step() (the runtime swaps snapshots between ticks).
  virtual void setParameters(const ControlParameters& parameters) noexcept = 0;
  virtual void reset() noexcept = 0;
  // One tick: guards on the tick's estimates, then the directive of the (possibly new) state.
  virtual FsmOutput step(const FsmInputs& in) noexcept = 0;
  virtual std::uint8_t stateValue() const noexcept = 0;  // the state enum's value
  virtual bool finished() const noexcept = 0;            // the machine's end state
  // The phases in which the servo runs on the camera's outputs.
  virtual bool cameraServoing() const noexcept { return false; }
  // The phase that closes the fingers on the object.
  virtual bool closing() const noexcept { return false; }
  // The state, named for a log, when it waits on the robot's own action (a closing, a move back):
  // such a state should end soon once both fingers are on the object. Null otherwise.
  virtual const char* waitingStateName() const noexcept { return nullptr; }
};

}  // namespace handover::core::fsm
