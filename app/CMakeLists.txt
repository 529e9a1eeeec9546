# handover_app: configuration loading, runtime and headless runner; handover-studio: main().
add_library(handover_app STATIC
  config/json_fields.cpp
  config/parameter_schema.cpp
  config/object_database.cpp
  config/scenario_file.cpp
  core_demo.cpp
  runtime/telemetry.cpp
  runtime/tick_task.cpp
  runtime/machine_kind.cpp
  task/pose_servo.cpp
  task/sim_handover_task.cpp
)
target_include_directories(handover_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handover_app PUBLIC handover_core handover_fsm handover_drivers handover_sim Qt6::Core PRIVATE handover_warnings)

add_subdirectory(recording)
# The headless runner and the SPEC §8 score (handover_headless).
add_subdirectory(headless)
# The realtime worker loop (handover_runtime).
add_subdirectory(runtime)

add_executable(handover-studio main.cpp)
target_compile_definitions(handover-studio PRIVATE HANDOVER_RESOURCE_DIR="${HANDOVER_RESOURCE_DIR}")
target_link_libraries(handover-studio PRIVATE handover_headless handover_app handover_ui
  handover_warnings)
