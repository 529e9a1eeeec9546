// The simulated world's arm: the virtual arm (drivers/virtual_arm), whose motion loads the object
// through the contacts.
#pragma once

#include "drivers/sim/planar.hpp"
#include "drivers/virtual_arm/virtual_arm.hpp"

namespace handover::drivers::sim {

using ArmModel = VirtualArm;
using ArmModelParameters = VirtualArmParameters;

}  // namespace handover::drivers::sim
