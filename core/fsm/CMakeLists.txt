# handover_fsm: the H2R, R2H and R2R state machines and their guards (docs/method.md §5, paper §3).
# Headers are included as "fsm/xxx.hpp" through handover_core's include root (core/).
add_library(handover_fsm STATIC
  fsm_support.cpp
  guards.cpp
  h2r_fsm.cpp
  r2h_fsm.cpp
  r2r_giver_fsm.cpp
  r2r_receiver_fsm.cpp
)
target_include_directories(handover_fsm PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handover_fsm PUBLIC handover_core PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_fsm)
