// Port of a robot arm as the handover needs it (an iiwa/SIA5F behind its velocity interface, or
// the simulated arm): an end-effector twist in, the end-effector pose out, and short relative
// motions for haptic cues, move-back and regrasp.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "drivers/ports/device_status.hpp"

namespace handover::drivers {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct ArmCommand {
  enum class Kind : std::uint8_t {
    Twist,           // follow twist (linear m/s, angular rad/s) in the world frame
    RelativeMotion,  // move by displacement (world frame, m) in `duration`, then back if
                     // `returnToStart` (a cue), with a smooth profile
    Stop,            // decelerate to rest
  };
  Kind kind = Kind::Stop;
  Vector6d twist = Vector6d::Zero();
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
  double duration = 0.0;  // s
  bool returnToStart = false;
  std::uint32_t motionId = 0;  // echoed in ArmState when that relative motion is done
};

struct ArmState {
  double stamp = 0.0;                                          // s
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();      // end effector in the world
  Vector6d twist = Vector6d::Zero();                           // measured, world frame
  std::uint32_t completedMotionId = 0;                         // last finished relative motion
  DeviceStatus status = DeviceStatus::Ok;
};

class ArmPort {
 public:
  virtual ~ArmPort() = default;
  virtual void command(const ArmCommand& command) = 0;  // non-blocking, newest wins
  virtual ArmState state() const = 0;
};

}  // namespace handover::drivers
