// The simulated objects with their grasp configuration (camera pose at the grasp, cMo*) from
// which the offline target images are rendered (resources/targets/, handover_make_targets).
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>

#include <string>
#include <vector>

#include "drivers/sim_camera/textured_object.hpp"

namespace handover::drivers {

struct SimObject {
  TexturedObject object;
  vpHomogeneousMatrix graspPose;  // cMo*: the object seen from the camera at the grasp
};

// Camera on the +z side of the object, `standoff` m from the object origin, looking at it
// (camera x = object x, camera z = −object z).
vpHomogeneousMatrix frontViewPose(double standoff);

// "box_textured": six independent textures; "box_twin": +x face near-identical to the front.
std::vector<SimObject> simObjectCatalog();
SimObject simObject(const std::string& id);  // std::invalid_argument for an unknown id

}  // namespace handover::drivers
