# handover_vision: keypoints, rigid fit (Eq. 6), outlier removal (Eq. 7), reference (Eq. 5) and
# servo (Eq. 4), KLT tracking, target images and the per-frame VisionPipeline (SPEC §4).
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

# ViSP 3.5's vpArray2D.h declares its constructors and destructor as `vpArray2D<Type>(…)`, which
# C++20 forbids (g++ 12 rejects every ViSP header that includes it). Without editing the system
# or copying ViSP into the repo: derive a corrected header from the installed one at configure
# time (only those declarations change) and put it before ViSP's include directory, for this
# library and everything that links it. (A project-wide fix belongs on handover_visp.)
set(HANDOVER_VISP_COMPAT_DIR "${CMAKE_BINARY_DIR}/visp_cxx20")
find_file(HANDOVER_VISP_ARRAY2D visp3/core/vpArray2D.h PATHS ${VISP_INCLUDE_DIRS} NO_DEFAULT_PATH)
if(NOT HANDOVER_VISP_ARRAY2D)
  message(FATAL_ERROR "visp3/core/vpArray2D.h not found in VISP_INCLUDE_DIRS=${VISP_INCLUDE_DIRS}")
endif()
file(READ "${HANDOVER_VISP_ARRAY2D}" _array2d)
string(REPLACE "vpArray2D<Type>(" "vpArray2D(" _array2d "${_array2d}")
string(REPLACE "~vpArray2D<Type>()" "~vpArray2D()" _array2d "${_array2d}")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/vpArray2D.h.in" "${_array2d}")
configure_file("${CMAKE_CURRENT_BINARY_DIR}/vpArray2D.h.in"
  "${HANDOVER_VISP_COMPAT_DIR}/visp3/core/vpArray2D.h" COPYONLY)  # rewritten only on change
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${HANDOVER_VISP_ARRAY2D}")
target_include_directories(handover_vision SYSTEM BEFORE PUBLIC "${HANDOVER_VISP_COMPAT_DIR}")
