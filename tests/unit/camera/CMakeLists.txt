# The RGB-D camera's calibration file and depth-to-colour registration without a device
# (drivers/camera).
set(HANDOVER_TEST_KIND unit)
handover_add_gtest(test_camera_registration SOURCES test_camera_registration.cpp
  LIBS handover_camera)
