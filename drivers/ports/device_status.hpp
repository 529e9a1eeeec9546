// Health of a device as every port reports it: faults are values, never exceptions, in the tick.
#pragma once

#include <cstdint>

namespace handover::drivers {

enum class DeviceStatus : std::uint8_t {
  Ok,
  Stale,         // no new sample within the expected period
  Disconnected,  // the link is down (cable, serial port, network)
  Fault,         // the device reports an error (see the port's fault code)
};

const char* deviceStatusName(DeviceStatus status);

}  // namespace handover::drivers
