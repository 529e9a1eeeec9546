// Names of the safe-hold reasons.
#include "runtime/tick_task.hpp"

namespace handover::app {

const char* holdReasonName(HoldReason reason) {
  switch (reason) {
    case HoldReason::None:
      return "none";
    case HoldReason::Operator:
      return "operator hold";
    case HoldReason::EmergencyStop:
      return "emergency stop";
    case HoldReason::SensorSilent:
      return "fingertip sensor silent";
    case HoldReason::DeviceFault:
      return "device fault";
    case HoldReason::DeadlineMisses:
      return "missed deadlines";
    case HoldReason::NonFiniteInput:
      return "non-finite input";
    case HoldReason::ForceNoise:
      return "force noise";
  }
  return "unknown";
}

}  // namespace handover::app
