// The offline target image of docs/method.md §4 from the simulated camera: the noise-free
// ("averaged") capture of an object seen at its grasp configuration, written as a target file. Both
// target generators use it (the simulated catalogue's and the objects of resources/objects.json).
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>

#include <string>

#include "drivers/sim_camera/sim_rgbd_camera.hpp"
#include "drivers/sim_camera/textured_object.hpp"

namespace handover::drivers {

// Renders `object` seen with pose cMo (no noise) and saves it to `path` (core::saveTargetImage).
void writeTargetImage(const TexturedObject& object, const SimCameraConfig& config,
                      const vpHomogeneousMatrix& cMo, const std::string& path);

}  // namespace handover::drivers
