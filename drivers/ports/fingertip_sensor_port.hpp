// Port of the two fingertip force/torque sensors of one gripper (e.g. SUNTouch over serial at
// 500 Hz, or the simulated sensors): timestamped 6-D wrenches in the fingertip frames of
// core/grasp/grasp_wrench.hpp (the load the object applies to each fingertip, z into the finger).
#pragma once

#include <array>
#include <cstdint>

#include "core/grasp/grasp_wrench.hpp"
#include "drivers/ports/device_status.hpp"

namespace handover::drivers {

struct FingertipSample {
  double stamp = 0.0;          // s, the source's monotonic clock, when the sample was taken
  std::uint32_t sequence = 0;  // increments with every new sample; equal → nothing new
  std::array<core::Wrench, 2> fingers{};
  DeviceStatus status = DeviceStatus::Ok;
};

class FingertipSensorPort {
 public:
  virtual ~FingertipSensorPort() = default;
  // The newest sample (non-blocking, no allocation). A sample whose sequence did not change is
  // old; one with status != Ok must not be used to lower the grip.
  virtual FingertipSample latest() const = 0;
};

}  // namespace handover::drivers
