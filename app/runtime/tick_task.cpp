// The one tick function of the loops; the names of the safe-hold reasons and what each does
// with the grip.
#include "app/runtime/tick_task.hpp"

namespace handover::app {

void runTaskTick(TickTask& task, const TickContext& context, std::uint32_t parameterVersion,
                 bool overrun, TelemetryRecord& record) noexcept {
  record = TelemetryRecord{};
  record.tick = context.tick;
  record.time = task.time();
  record.parameterVersion = parameterVersion;
  record.period = context.measuredPeriod;
  record.overrun = overrun;
  task.tick(context, record);
}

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
    case HoldReason::FingertipFault:
      return "fingertip sensor fault";
    case HoldReason::ImplausibleSample:
      return "implausible sample";
  }
  return "unknown";
}

std::optional<HoldReason> holdReasonFromName(std::string_view name) {
  for (int value = 0; value <= static_cast<int>(HoldReason::ImplausibleSample); ++value) {
    const auto reason = static_cast<HoldReason>(value);
    if (name == holdReasonName(reason)) return reason;
  }
  return std::nullopt;
}

bool holdTrustsFingertips(HoldReason reason) {
  switch (reason) {
    case HoldReason::None:
    case HoldReason::Operator:
    case HoldReason::EmergencyStop:
    case HoldReason::DeviceFault:
    case HoldReason::DeadlineMisses:
      return true;
    case HoldReason::SensorSilent:
    case HoldReason::NonFiniteInput:
    case HoldReason::ForceNoise:
    case HoldReason::FingertipFault:
    case HoldReason::ImplausibleSample:
      break;
  }
  return false;
}

const char* holdGripRule(HoldReason reason) {
  switch (reason) {
    case HoldReason::None:
      return "";
    case HoldReason::Operator:
    case HoldReason::EmergencyStop:
    case HoldReason::DeviceFault:
    case HoldReason::DeadlineMisses:
      return "grip kept, slip avoidance on";
    case HoldReason::SensorSilent:
      return "grip frozen: no fresh fingertip sample to estimate the load from";
    case HoldReason::NonFiniteInput:
      return "grip frozen: the fingertips' values are not finite";
    case HoldReason::ForceNoise:
      return "grip frozen: the fingertips' noise hides the forces the guards compare";
    case HoldReason::FingertipFault:
      return "grip frozen: the fingertip sensor reports a fault";
    case HoldReason::ImplausibleSample:
      return "grip frozen: a sample no sensor can produce";
  }
  return "grip frozen";
}

}  // namespace handover::app
