// The noise-free target capture (see target_capture.hpp).
#include "drivers/sim_camera/target_capture.hpp"

#include "core/vision/target_image.hpp"

namespace handover::drivers {

void writeTargetImage(const TexturedObject& object, const SimCameraConfig& config,
                      const vpHomogeneousMatrix& cMo, const std::string& path) {
  SimRgbdCamera camera(object, config);
  RgbdFrame frame;
  camera.render(cMo, frame, false);  // the averaged (noise-free) offline capture
  core::saveTargetImage(path, core::TargetImage{frame.color, frame.depth, frame.intrinsics});
}

}  // namespace handover::drivers
