# Unit tests of the control core and the configuration loaders, and (folders below) of each area.
# Every test here is labelled `unit` (the inner loop: scripts/test -L unit).
set(HANDOVER_TEST_KIND unit)
handover_add_gtest(test_limit_surface SOURCES test_limit_surface.cpp LIBS handover_core)
handover_add_gtest(test_slip_observer SOURCES test_slip_observer.cpp LIBS handover_core)
handover_add_gtest(test_grip_controller SOURCES test_grip_controller.cpp LIBS handover_core)
handover_add_gtest(test_grasp_estimation SOURCES test_grasp_estimation.cpp LIBS handover_core)
# docs/method.md §6 live: the fingertips' noise and what it leaves on the guards' signals.
handover_add_gtest(test_sensor_noise SOURCES test_sensor_noise.cpp LIBS handover_core)
handover_add_gtest(test_tick_allocation SOURCES test_tick_allocation.cpp LIBS handover_core handover_allocation_counter)
handover_add_gtest(test_config SOURCES test_config.cpp LIBS handover_app)
# The commands' one parser: values, refusals and the generated --help (app/cli).
handover_add_gtest(test_command_line SOURCES test_command_line.cpp LIBS handover_cli)
# The stages of a controller tick, each alone (app/control/controller_stages.hpp).
handover_add_gtest(test_controller_stages SOURCES test_controller_stages.cpp LIBS handover_app)
# Each safe hold's grip rule on a controller of fake ports (docs/safety.md).
handover_add_gtest(test_controller_holds SOURCES test_controller_holds.cpp LIBS handover_app)
# A sample no sensor can produce: the port checks and every statistic fed 1e300, ±∞, NaN.
handover_add_gtest(test_sample_checks SOURCES test_sample_checks.cpp LIBS handover_drivers)
# The objects' target images for the camera servo: names, the grasps rendered, the lookup.
handover_add_gtest(test_object_targets SOURCES test_object_targets.cpp LIBS handover_app)
add_dependencies(test_object_targets handover_object_targets)

# Each area's tests in its own folder.
add_subdirectory(fsm)
add_subdirectory(vision)
add_subdirectory(sim)
add_subdirectory(recording)
add_subdirectory(runtime)
add_subdirectory(wsg)
add_subdirectory(suntouch)
add_subdirectory(camera)

# Study files: grid expansion, runs, shards, fingerprint, messages (app/study).
handover_add_gtest(test_study_file SOURCES test_study_file.cpp LIBS handover_study)

# The controller sees only the device ports: nothing it includes comes from drivers/sim* or app/task.
handover_add_test(NAME ControllerSeesOnlyPorts
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_controller_sees_only_ports.cmake)
