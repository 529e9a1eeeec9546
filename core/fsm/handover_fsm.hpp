// The four handover state machines of docs/method.md §5 in one include: H2R, R2H, R2R giver and
// receiver. FsmInputs (fields, units, sign conventions, faults) is documented in fsm/fsm_types.hpp.
#pragma once

#include "core/fsm/fsm_types.hpp"
#include "core/fsm/guards.hpp"
#include "core/fsm/h2r_fsm.hpp"
#include "core/fsm/r2h_fsm.hpp"
#include "core/fsm/r2r_giver_fsm.hpp"
#include "core/fsm/r2r_receiver_fsm.hpp"
