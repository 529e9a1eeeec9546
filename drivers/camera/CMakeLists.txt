# handover_camera: RGB-D cameras behind the camera port — a V4L2 camera through OpenCV (any UVC
# colour camera; a RealSense D4xx's colour and Z16 depth nodes), a folder of recorded frames and
# its writer, and depth-to-colour registration from a calibration file of ours.
add_library(handover_camera STATIC
  rgbd_calibration.cpp
  depth_registration.cpp
  image_conversion.cpp
  frame_folder.cpp
  uvc_rgbd_camera.cpp
)
target_link_libraries(handover_camera PUBLIC handover_drivers opencv_core
  PRIVATE opencv_imgcodecs opencv_videoio handover_warnings)
target_include_directories(handover_camera SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
handover_use_precompiled_headers(handover_camera)
