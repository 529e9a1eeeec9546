# handover_sim_camera: the simulated eye-in-hand RGB-D camera (procedural textures, ViSP image
# simulator, ray-plane depth, giver motion) and the generator of the offline target images.
add_library(handover_sim_camera STATIC
  procedural_texture.cpp
  textured_object.cpp
  sim_rgbd_camera.cpp
  giver_motion.cpp
  sim_objects.cpp
  target_capture.cpp
)
target_link_libraries(handover_sim_camera PUBLIC handover_vision handover_drivers
  PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_sim_camera)

# Writes the offline target image of every simulated object (resources/targets/README.md).
add_executable(handover_make_targets make_targets.cpp)
target_link_libraries(handover_make_targets PRIVATE handover_sim_camera handover_warnings)
handover_use_precompiled_headers(handover_make_targets)

# The target images are generated at build time from the simulated camera (not committed).
set(HANDOVER_TARGET_DIR "${CMAKE_BINARY_DIR}/resources/targets" CACHE INTERNAL "")
add_custom_command(
  OUTPUT "${HANDOVER_TARGET_DIR}/box_textured.hvt" "${HANDOVER_TARGET_DIR}/box_twin.hvt"
  COMMAND handover_make_targets "${HANDOVER_TARGET_DIR}"
  DEPENDS handover_make_targets
  COMMENT "Rendering the simulated objects' target images")
add_custom_target(handover_targets
  DEPENDS "${HANDOVER_TARGET_DIR}/box_textured.hvt" "${HANDOVER_TARGET_DIR}/box_twin.hvt")
