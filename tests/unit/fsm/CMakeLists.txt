# Unit tests of the fsm area: the guards, the four state machines driven by synthetic inputs,
# their safe behaviour on faults, and a check that step() never allocates.
handover_add_gtest(test_fsm_guards SOURCES test_fsm_guards.cpp LIBS handover_fsm)
handover_add_gtest(test_fsm_machines
  SOURCES test_fsm_h2r.cpp test_fsm_r2h.cpp test_fsm_r2r_giver.cpp test_fsm_r2r_receiver.cpp
  LIBS handover_fsm)
handover_add_gtest(test_fsm_faults SOURCES test_fsm_faults.cpp LIBS handover_fsm)
handover_add_gtest(test_fsm_allocation SOURCES test_fsm_allocation.cpp LIBS handover_fsm handover_allocation_counter)
# `cmake --build <dir> --target test_fsm` builds every fsm test.
add_custom_target(test_fsm DEPENDS test_fsm_guards test_fsm_machines test_fsm_faults
  test_fsm_allocation)
