// handover_make_object_targets OBJECTS_JSON OUT_DIR: renders the target image (grasp view) of
// every object of resources/objects.json with the simulated eye-in-hand camera and writes
// OUT_DIR/object_<id>.hvt (run at build time; the task's H2R servo loads them).
#include <QString>
#include <exception>
#include <filesystem>
#include <iostream>

#include "config/object_database.hpp"
#include "drivers/sim_camera/target_capture.hpp"
#include "vision/eye_in_hand.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: handover_make_object_targets OBJECTS_JSON OUT_DIR\n";
    return 2;
  }
  try {
    using namespace handover;
    const auto database = app::ObjectDatabase::load(QString::fromLocal8Bit(argv[1]));
    const std::filesystem::path dir(argv[2]);
    std::filesystem::create_directories(dir);
    const Eigen::Isometry3d gMc = app::gripperFromCamera();
    for (const app::ObjectSpec& object : database.objects()) {
      const Eigen::Vector3d size(object.size[0], object.size[1], object.size[2]);
      const drivers::sim::Vector2 graspPoint(-object.graspToCog[0], -object.graspToCog[1]);
      const auto path = dir / app::objectTargetFileName(object.id);
      drivers::writeTargetImage(app::simulatedObject(object.id, size), app::eyeInHandCameraConfig(),
                                app::graspCameraFromObject(graspPoint, app::kTargetGraspAngle, gMc),
                                path.string());
      std::cout << "wrote " << path.string() << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "handover_make_object_targets: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
