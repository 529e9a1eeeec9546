# Unit tests of the vision area (docs/method.md §4): Eq. 6/7 fit, Eq. 5 reference, Eq. 4 servo, triple
# buffer, target files, and the closed loop on the simulated RGB-D camera.
handover_add_gtest(test_vision_fit SOURCES test_rigid_fit.cpp LIBS handover_vision)
handover_add_gtest(test_vision_servo SOURCES test_servo_reference.cpp test_point_servo.cpp
  test_triple_buffer.cpp LIBS handover_vision)

# Tests on the simulated camera read the target images generated at build time (their folder:
# HANDOVER_TARGET_DIR of build_paths.hpp).
foreach(name test_vision_sim test_vision_closed_loop)
  if(name STREQUAL test_vision_sim)
    set(sources test_target_image.cpp test_matching.cpp test_pipeline_states.cpp
      test_camera_render.cpp)
  else()
    set(sources test_closed_loop.cpp)
  endif()
  handover_add_gtest(${name} SOURCES ${sources} LIBS handover_sim_camera handover_vision)
  add_dependencies(${name} handover_targets)
endforeach()
