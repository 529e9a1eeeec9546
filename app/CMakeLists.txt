# The application's libraries, each only on what it needs (docs/architecture.md "Libraries"):
#   handover_controller    one robot's controller on the device ports (app/control), the tick's
#                          contract and telemetry (app/runtime): no simulator, no camera renderer
#   handover_config        the JSON loaders (parameters, objects) and operator scripts
#   handover_cli           the commands' parser, usage errors and --help
#   handover_camera_servo  the eye-in-hand servo on a camera port: mount, twist, vision thread
#   handover_app           the simulated world's task: scenarios, the simulated camera's stage
find_package(Threads REQUIRED)
add_library(handover_controller STATIC
  control/controller_stages.cpp
  control/robot_controller.cpp
  runtime/telemetry.cpp
  runtime/tick_task.cpp
  runtime/machine_kind.cpp
)
target_include_directories(handover_controller PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handover_controller PUBLIC handover_core handover_fsm handover_drivers
  PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_controller)

add_library(handover_config STATIC
  config/json_fields.cpp
  config/parameter_schema.cpp
  config/object_database.cpp
  session/operator_script.cpp
)
target_link_libraries(handover_config PUBLIC handover_controller Qt6::Core PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_config)

# The commands' one parser on QCommandLineParser, their usage errors and --help (handover_cli).
add_library(handover_cli STATIC cli/command_line.cpp)
target_link_libraries(handover_cli PUBLIC handover_config Qt6::Core PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_cli)

add_library(handover_camera_servo STATIC
  vision/camera_mount.cpp
  vision/camera_servo.cpp
  vision/camera_snapshot.cpp
  vision/port_vision_thread.cpp
)
target_link_libraries(handover_camera_servo PUBLIC handover_controller handover_vision
  Threads::Threads PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_camera_servo)

add_library(handover_app STATIC
  config/scenario_file.cpp
  config/scenario_catalog.cpp
  core_demo.cpp
  task/sim_handover_task.cpp
  vision/eye_in_hand.cpp
  vision/object_targets.cpp
  vision/sim_vision_stage.cpp
  vision/vision_thread.cpp
)
target_link_libraries(handover_app PUBLIC handover_controller handover_config handover_camera_servo
  handover_sim handover_sim_camera Qt6::Core Threads::Threads PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_app)
# The build's folders (resources, target images; app/build_folders.hpp): the one generated source
# that holds this checkout's absolute paths, in a library of its own, so that every other
# translation unit of another clone hits the ccache.
configure_file(build_folders.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/build_folders.cpp"
  @ONLY)
add_library(handover_build_folders STATIC "${CMAKE_CURRENT_BINARY_DIR}/generated/build_folders.cpp")
target_include_directories(handover_build_folders PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handover_build_folders PRIVATE handover_warnings)
target_link_libraries(handover_app PUBLIC handover_build_folders)

# The target images of every object of resources/objects.json, seen by the simulated eye-in-hand
# camera (app/vision/eye_in_hand.hpp) at its default grasp and at each grasp robots[0] of a
# shipped scenario servos to (app/vision/object_targets.hpp), rendered at build time into the
# same folder as the simulated catalogue's (drivers/sim_camera).
add_executable(handover_make_object_targets vision/make_object_targets.cpp)
target_link_libraries(handover_make_object_targets PRIVATE handover_app handover_warnings)
handover_use_precompiled_headers(handover_make_object_targets)
set(HANDOVER_OBJECTS_JSON "${CMAKE_SOURCE_DIR}/resources/objects.json")
set(HANDOVER_SCENARIO_DIR "${CMAKE_SOURCE_DIR}/resources/scenarios")
file(GLOB HANDOVER_SCENARIO_FILES CONFIGURE_DEPENDS "${HANDOVER_SCENARIO_DIR}/*.json")
add_custom_command(
  OUTPUT "${HANDOVER_TARGET_DIR}/object_targets.stamp"
  COMMAND handover_make_object_targets "${HANDOVER_OBJECTS_JSON}" "${HANDOVER_SCENARIO_DIR}"
          "${HANDOVER_TARGET_DIR}"
  COMMAND ${CMAKE_COMMAND} -E touch "${HANDOVER_TARGET_DIR}/object_targets.stamp"
  DEPENDS handover_make_object_targets "${HANDOVER_OBJECTS_JSON}" ${HANDOVER_SCENARIO_FILES}
  COMMENT "Rendering the objects' target images (eye-in-hand grasp view)")
add_custom_target(handover_object_targets ALL
  DEPENDS "${HANDOVER_TARGET_DIR}/object_targets.stamp")

add_subdirectory(recording)
# The headless runner and the docs/method.md §8 score (handover_headless).
add_subdirectory(headless)
# Studies: parameter grids over seeds, shards and their merge (handover_study).
add_subdirectory(study)
# The realtime worker loop (handover_runtime).
add_subdirectory(runtime)

# The hardware rig: hardware profiles, the rig backend on the device drivers, --hardware
# (handover_hardware).
add_library(handover_hardware STATIC
  hardware/hardware_profile.cpp
  hardware/hardware_rig.cpp
  hardware/hardware_command.cpp
)
target_link_libraries(handover_hardware PUBLIC handover_controller handover_config
  handover_camera_servo handover_recording handover_runtime handover_wsg handover_suntouch
  handover_camera handover_virtual_arm handover_build_folders handover_cli
  PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_hardware)

add_executable(handover-studio main.cpp)
target_compile_definitions(handover-studio PRIVATE HANDOVER_VERSION="${PROJECT_VERSION}")
add_dependencies(handover-studio handover_object_targets)
target_link_libraries(handover-studio PRIVATE handover_headless handover_study handover_hardware
  handover_app handover_cli handover_ui handover_warnings)
handover_use_precompiled_headers(handover-studio)

# cmake --install: the program, its resources and target images (found beside the binary as
# <prefix>/share/handover-studio), the desktop entry and the icon.
include(GNUInstallDirs)
install(TARGETS handover-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_SOURCE_DIR}/resources/parameters.json ${CMAKE_SOURCE_DIR}/resources/objects.json
  DESTINATION ${CMAKE_INSTALL_DATADIR}/handover-studio)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/scenarios ${CMAKE_SOURCE_DIR}/resources/studies
  ${CMAKE_SOURCE_DIR}/resources/hardware
  DESTINATION ${CMAKE_INSTALL_DATADIR}/handover-studio)
install(DIRECTORY ${HANDOVER_TARGET_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/handover-studio/targets
  FILES_MATCHING PATTERN "*.hvt")
install(FILES ${CMAKE_SOURCE_DIR}/resources/handover-studio.desktop
  DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${CMAKE_SOURCE_DIR}/resources/icons/handover-studio.svg
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

# The window's live run: task (simulated world or hardware rig), worker, camera and recorder of
# one run (handover_session).
add_library(handover_session STATIC session/live_run.cpp)
target_link_libraries(handover_session PUBLIC handover_runtime handover_headless handover_recording
  handover_hardware
  PRIVATE handover_warnings)
