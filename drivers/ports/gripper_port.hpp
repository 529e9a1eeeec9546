// Port of a parallel gripper (WSG-50/32 through its force loop on the host, or the simulated
// one): a grip-force reference or a finger velocity in; width, speed and measured force out.
#pragma once

#include <cstdint>

#include "drivers/ports/device_status.hpp"

namespace handover::drivers {

struct GripperCommand {
  enum class Kind : std::uint8_t {
    Force,     // track forceReference with the host-side force loop
    Velocity,  // move the fingers at fingerVelocity (closing < 0, opening > 0)
    Open,      // open to the maximum width at the maximum speed
    Stop,      // hold the current width
  };
  Kind kind = Kind::Stop;
  double forceReference = 0.0;  // N, the grip force f_n: sum of both fingers' normal forces
  double fingerVelocity = 0.0;  // m/s, rate of change of the opening width
};

struct GripperState {
  double stamp = 0.0;         // s
  double width = 0.0;         // m, opening between the fingertips
  double speed = 0.0;         // m/s, d(width)/dt
  double measuredForce = 0.0;  // N, the gripper's own force estimate (sum of both fingers)
  double maxForce = 80.0;     // N, the device limit
  double maxWidth = 0.11;     // m
  DeviceStatus status = DeviceStatus::Ok;
  std::uint32_t faultCode = 0;  // device specific, 0 when none
};

class GripperPort {
 public:
  virtual ~GripperPort() = default;
  // Non-blocking: the newest command wins; real grippers accept a new one at 50 Hz.
  virtual void command(const GripperCommand& command) = 0;
  virtual GripperState state() const = 0;
};

}  // namespace handover::drivers
