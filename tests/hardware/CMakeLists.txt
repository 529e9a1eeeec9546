# The hardware drivers against stand-in device processes (wsg-peer on loopback, suntouch-peer on a
# pseudo-terminal): real sockets and serial lines, real child processes, the drivers' own threads. Labelled integration; the driver-thread tests
# also realtime (they run on the wall clock).
set(HANDOVER_TEST_KIND integration)

# The stand-in WSG gripper (also usable by hand: build/<preset>/tests/hardware/wsg-peer --help).
add_executable(wsg-peer wsg_peer.cpp)
target_include_directories(wsg-peer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wsg-peer PRIVATE handover_warnings)

handover_add_gtest(test_wsg_driver SOURCES test_wsg_driver.cpp
  LIBS handover_wsg handover_allocation_counter LABELS realtime)
add_dependencies(test_wsg_driver wsg-peer)

# The stand-in SUNTouch fingertip on a pseudo-terminal.
add_executable(suntouch-peer suntouch_peer.cpp)
target_include_directories(suntouch-peer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(suntouch-peer PRIVATE handover_warnings)

handover_add_gtest(test_suntouch_driver SOURCES test_suntouch_driver.cpp
  LIBS handover_suntouch handover_allocation_counter LABELS realtime)
add_dependencies(test_suntouch_driver suntouch-peer)

# One robot's devices (a WSG, two SUNTouch fingertips) answering from the simulated world in real
# time: the whole-handover test of the rig.
add_executable(world-peer world_peer.cpp)
target_include_directories(world-peer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(world-peer PRIVATE handover_app handover_sim Threads::Threads handover_warnings)

# The rig backend and --hardware on those peers (hardware profiles, device checks by name, the
# controller in real time on the devices).
handover_add_gtest(test_hardware_rig SOURCES test_hardware_rig.cpp
  LIBS handover_hardware handover_app handover_allocation_counter LABELS realtime)
add_dependencies(test_hardware_rig wsg-peer suntouch-peer world-peer handover_object_targets)
target_include_directories(test_hardware_rig PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration)

# The RGB-D camera ports without a camera: recorded frames of the simulated camera through the
# folder camera into the vision pipeline, and a V4L2 device that is not there.
handover_add_gtest(test_camera_folder SOURCES test_camera_folder.cpp
  LIBS handover_camera handover_sim_camera handover_vision Qt6::Core)
target_include_directories(test_camera_folder PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit/vision)
add_dependencies(test_camera_folder handover_targets)
