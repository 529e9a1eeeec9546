// The simulated parallel gripper (WSG-like): finger position and speed with a motor lag and
// limits, velocity commands latched at 50 Hz, and the host-side force loop that turns a grip-force
// reference into finger velocity (response ≈ 0.15 s). Implements the GripperPort.
#pragma once

#include "drivers/ports/gripper_port.hpp"

namespace handover::drivers::sim {

struct GripperModelParameters {
  double commandRate = 50.0;        // Hz at which commands reach the fingers (LUA script limit)
  double maxWidth = 0.11;           // m
  double maxSpeed = 0.1;            // m/s of the opening width
  double maxAcceleration = 5.0;     // m/s²
  double motorTimeConstant = 0.01;  // s, finger speed follows the command with this lag
  double forceLoopGain = 0.004;     // m/s per N of force error (host-side loop)
  double approachSpeed = 0.05;      // m/s closing while no force is felt
  double maxForce = 80.0;           // N, sum of both fingers
};

class GripperModel : public GripperPort {
 public:
  explicit GripperModel(GripperModelParameters parameters = {}, double initialWidth = 0.11);

  void command(const GripperCommand& command) override { pending_ = command; }
  GripperState state() const override { return state_; }

  // Advance by h at time t (end of the step), given the grip force the fingers feel now (sum).
  void step(double t, double h, double measuredForce);

  double width() const { return state_.width; }
  void setWidth(double width) { state_.width = width; }
  void setStatus(DeviceStatus status, std::uint32_t faultCode = 0);

 private:
  GripperModelParameters parameters_;
  GripperCommand pending_;
  GripperCommand active_;
  double velocityCommand_ = 0.0;
  double nextLatch_ = 0.0;
  GripperState state_;
};

}  // namespace handover::drivers::sim
