// Simulated gripper actuator and its host-side force loop.
#include "drivers/sim/gripper_model.hpp"

#include <algorithm>
#include <cmath>

namespace handover::drivers::sim {

GripperModel::GripperModel(GripperModelParameters parameters, double initialWidth)
    : parameters_(parameters) {
  state_.width = initialWidth;
  state_.maxWidth = parameters.maxWidth;
  state_.maxForce = parameters.maxForce;
}

void GripperModel::setStatus(DeviceStatus status, std::uint32_t faultCode) {
  state_.status = status;
  state_.faultCode = faultCode;
}

void GripperModel::step(double t, double h, double measuredForce) {
  state_.stamp = t;
  state_.measuredForce = measuredForce;
  if (state_.status != DeviceStatus::Ok) {
    velocityCommand_ = 0.0;  // a faulted gripper holds its fingers where they are
  } else if (t + 1e-12 >= nextLatch_) {
    // Commands reach the fingers at the command rate; the newest one wins.
    active_ = pending_;
    nextLatch_ = t + 1.0 / parameters_.commandRate;
    switch (active_.kind) {
      case GripperCommand::Kind::Force: {
        const double reference = std::clamp(active_.forceReference, 0.0, parameters_.maxForce);
        if (measuredForce <= 0.0 && reference > 0.0) {
          velocityCommand_ = -parameters_.approachSpeed;  // close until the pads touch
        } else {
          // Opening width shrinks (negative speed) to raise the force.
          velocityCommand_ = -parameters_.forceLoopGain * (reference - measuredForce);
        }
        break;
      }
      case GripperCommand::Kind::Velocity:
        velocityCommand_ = active_.fingerVelocity;
        break;
      case GripperCommand::Kind::Open:
        velocityCommand_ = parameters_.maxSpeed;
        break;
      case GripperCommand::Kind::Stop:
        velocityCommand_ = 0.0;
        break;
    }
    velocityCommand_ = std::clamp(velocityCommand_, -parameters_.maxSpeed, parameters_.maxSpeed);
  }
  double target = velocityCommand_;
  if (measuredForce >= parameters_.maxForce && target < 0.0) target = 0.0;  // motor limit
  // First-order motor lag with an acceleration limit.
  const double accel = std::clamp((target - state_.speed) / parameters_.motorTimeConstant,
                                  -parameters_.maxAcceleration, parameters_.maxAcceleration);
  double speed = state_.speed + std::clamp(accel * h, -std::abs(target - state_.speed),
                                           std::abs(target - state_.speed));
  double width = state_.width + speed * h;
  if (width <= 0.0 || width >= parameters_.maxWidth) {
    width = std::clamp(width, 0.0, parameters_.maxWidth);
    speed = 0.0;
  }
  state_.speed = speed;
  state_.width = width;
}

}  // namespace handover::drivers::sim
