# handover_drivers: the device ports (ports/) and their implementations: sim/ (the simulated
# world), sim_camera/, and the hardware drivers wsg/, suntouch/ and camera/. Depends on core only
# for shared value types.
add_library(handover_drivers STATIC
  ports/device_status.cpp
  ports/sample_check.cpp
)
target_include_directories(handover_drivers PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handover_drivers PUBLIC handover_core handover_visp PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_drivers)

add_subdirectory(virtual_arm)
add_subdirectory(sim)
add_subdirectory(sim_camera)
add_subdirectory(wsg)
add_subdirectory(suntouch)
add_subdirectory(camera)
