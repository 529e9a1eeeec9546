// A headless demonstration of the grip-control core: the minimum grip force f_nLS it computes for
// each Table 1 object under a few loads, and the ν_w − ν_s hysteresis check of docs/method.md §6.
#pragma once

#include <ostream>

#include "app/config/object_database.hpp"
#include "core/params/control_parameters.hpp"

namespace handover::app {

void printCoreDemo(std::ostream& out, const ObjectDatabase& objects,
                   const core::ControlParameters& parameters);

}  // namespace handover::app
