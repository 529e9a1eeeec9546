// Names of the state machines, as their classes spell them (kMachineName).
#include "app/runtime/machine_kind.hpp"

#include <cstring>

#include "core/fsm/handover_fsm.hpp"

namespace handover::app {

const char* machineKindName(MachineKind kind) {
  switch (kind) {
    case MachineKind::H2R:
      return core::fsm::H2rFsm::kMachineName;
    case MachineKind::R2H:
      return core::fsm::R2hFsm::kMachineName;
    case MachineKind::R2RGiver:
      return core::fsm::R2rGiverFsm::kMachineName;
    case MachineKind::R2RReceiver:
      return core::fsm::R2rReceiverFsm::kMachineName;
    case MachineKind::None:
      break;
  }
  return "none";
}

MachineKind machineKindFromName(const std::string& name) {
  return machineKindOf(name.c_str());
}

MachineKind machineKindOf(const char* name) noexcept {
  if (name == nullptr) return MachineKind::None;
  for (const MachineKind kind :
       {MachineKind::H2R, MachineKind::R2H, MachineKind::R2RGiver, MachineKind::R2RReceiver}) {
    if (std::strcmp(name, machineKindName(kind)) == 0) return kind;
  }
  return MachineKind::None;
}

}  // namespace handover::app
