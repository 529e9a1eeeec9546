# Unit tests of the vision area (SPEC §4): Eq. 6/7 fit, Eq. 5 reference, Eq. 4 servo, triple
# buffer, target files, and the closed loop on the simulated RGB-D camera.
handover_add_gtest(test_vision_fit SOURCES test_rigid_fit.cpp LIBS handover_vision)
handover_add_gtest(test_vision_servo SOURCES test_servo_reference.cpp test_point_servo.cpp
  test_triple_buffer.cpp LIBS handover_vision)
