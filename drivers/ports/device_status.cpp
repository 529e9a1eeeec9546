// Names of the device states, for messages and recordings.
#include "drivers/ports/device_status.hpp"

namespace handover::drivers {

const char* deviceStatusName(DeviceStatus status) {
  switch (status) {
    case DeviceStatus::Ok: return "ok";
    case DeviceStatus::Stale: return "stale";
    case DeviceStatus::Disconnected: return "disconnected";
    case DeviceStatus::Fault: return "fault";
  }
  return "unknown";
}

}  // namespace handover::drivers
