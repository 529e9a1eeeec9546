# handover_vision: keypoints, rigid fit (Eq. 6), outlier removal (Eq. 7), reference (Eq. 5) and
# servo (Eq. 4), KLT tracking, target images and the per-frame VisionPipeline (docs/method.md §4).
add_library(handover_vision STATIC
  rigid_fit.cpp
  servo_reference.cpp
  point_servo.cpp
  depth_points.cpp
  target_image.cpp
  keypoint_matcher.cpp
  point_tracker.cpp
  vision_pipeline.cpp
)
target_link_libraries(handover_vision
  PUBLIC handover_core Ceres::ceres handover_visp ${OpenCV_LIBS}
  PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_vision)
