// Which handover state machine a robot runs: shared by the task controller, the telemetry
// (RobotTelemetry::machine), the recorder and the replay.
#pragma once

#include <cstdint>
#include <string>

namespace handover::app {

enum class MachineKind : std::uint8_t { None = 0, H2R = 1, R2H = 2, R2RGiver = 3, R2RReceiver = 4 };
const char* machineKindName(MachineKind kind);             // the machines' kMachineName; "none"
MachineKind machineKindFromName(const std::string& name);  // None when unknown
// The same for a transition's machine name (TransitionEvent::machine): no allocation.
MachineKind machineKindOf(const char* name) noexcept;

}  // namespace handover::app
