// A virtual arm: a kinematic end effector in the handover plane with velocity and acceleration
// limits and a first-order lag, following a commanded twist or a short relative motion (haptic
// cue, move back, regrasp). Implements the ArmPort: the simulated world's arms (whose motion
// loads the object through the contacts) and a rig's arm until it has a driver of its own.
#pragma once

#include "core/geometry/planar.hpp"
#include "drivers/ports/arm_port.hpp"

namespace handover::drivers {

struct VirtualArmParameters {
  double lagTimeConstant = 0.03;         // s
  double maxLinearSpeed = 0.5;           // m/s
  double maxAngularSpeed = 1.5;          // rad/s
  double maxLinearAcceleration = 3.0;    // m/s²
  double maxAngularAcceleration = 10.0;  // rad/s²
};

class VirtualArm : public ArmPort {
 public:
  VirtualArm(VirtualArmParameters parameters, const core::PlanarPose& initialPose);

  void command(const ArmCommand& command) override;
  ArmState state() const override { return state_; }

  // Advance by h to time t.
  void step(double t, double h);

  // The commanded (reference) pose and twist the arm's controller tracks.
  const core::PlanarPose& pose() const { return pose_; }
  const core::PlanarTwist& twist() const { return twist_; }
  void setStatus(DeviceStatus status) { state_.status = status; }
  // What the robot measures of its end effector (a compliant arm deflects under contact forces).
  void setMeasured(const core::PlanarPose& pose, const core::PlanarTwist& twist);

 private:
  core::PlanarTwist commandedTwist(double t) const;

  VirtualArmParameters parameters_;
  core::PlanarPose pose_;
  core::PlanarTwist twist_;
  ArmCommand active_;
  double motionStart_ = -1.0;  // s, start of the active relative motion (< 0: none)
  bool motionPending_ = false;
  std::uint32_t lastMotionId_ = 0;
  ArmState state_;
};

}  // namespace handover::drivers
