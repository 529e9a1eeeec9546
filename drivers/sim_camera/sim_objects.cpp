// Catalogue of the simulated textured objects and their grasp poses.
#include "drivers/sim_camera/sim_objects.hpp"

#include <stdexcept>

namespace handover::drivers {

vpHomogeneousMatrix frontViewPose(double standoff) {
  vpHomogeneousMatrix oMc;  // camera in the object frame
  oMc[0][0] = 1.0;
  oMc[1][1] = -1.0;
  oMc[2][2] = -1.0;
  oMc[2][3] = standoff;
  return oMc.inverse();
}

std::vector<SimObject> simObjectCatalog() {
  const Eigen::Vector3d size(0.10, 0.14, 0.06);
  return {
      SimObject{makeTexturedBox("box_textured", size, 11u), frontViewPose(0.25)},
      SimObject{makeTwinFaceBox("box_twin", size, 23u), frontViewPose(0.25)},
  };
}

SimObject simObject(const std::string& id) {
  for (SimObject& o : simObjectCatalog()) {
    if (o.object.id == id) return o;
  }
  throw std::invalid_argument("simulated object '" + id +
                              "' is unknown; allowed: box_textured, box_twin");
}

}  // namespace handover::drivers
