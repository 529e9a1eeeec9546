# handover_core: the control laws, estimators, state machines and visual-servo math (docs/method.md §1–5).
# No Qt, no I/O, no threads.
add_library(handover_core STATIC
  contact/pressure_distribution.cpp
  contact/limit_surface.cpp
  estimation/slip_observer.cpp
  estimation/grasp_estimator.cpp
  estimation/sensor_noise.cpp
  control/grip_controller.cpp
  grasp/grasp_wrench.cpp
  params/control_parameters.cpp
)
target_include_directories(handover_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handover_core PUBLIC Eigen3::Eigen PRIVATE handover_warnings)
# The visual-servo math of docs/method.md §4 (core/vision) builds on Ceres and ViSP.
target_link_libraries(handover_core PUBLIC Ceres::ceres handover_visp)
handover_use_precompiled_headers(handover_core)

# The handover state machines (docs/method.md §5) and the visual-servo math (docs/method.md §4): own libraries on top
# of handover_core, so each area builds and is tested on its own.
add_subdirectory(fsm)
add_subdirectory(vision)
