# Fuzzing: the controller fed corrupted sample streams by a seeded generator (docs/safety.md).
# Labelled `fuzz`; `controller-stream-fuzz RUNS` runs it at scale for the figures of a note.
set(HANDOVER_TEST_KIND fuzz)
add_library(handover_controller_stream_fuzz STATIC controller_stream_fuzz.cpp)
target_include_directories(handover_controller_stream_fuzz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handover_controller_stream_fuzz PUBLIC handover_app handover_allocation_counter
  PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_controller_stream_fuzz)
add_executable(controller-stream-fuzz controller_stream_fuzz_main.cpp)
target_link_libraries(controller-stream-fuzz PRIVATE handover_controller_stream_fuzz handover_warnings)
handover_add_gtest(test_controller_stream SOURCES test_controller_stream.cpp
  LIBS handover_controller_stream_fuzz)
