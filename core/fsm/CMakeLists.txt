# handover_fsm: the H2R, R2H and R2R state machines and their guards (SPEC §5); filled by the state-machine issue.
add_library(handover_fsm INTERFACE)
target_link_libraries(handover_fsm INTERFACE handover_core)
