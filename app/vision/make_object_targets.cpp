// handover_make_object_targets OBJECTS_JSON SCENARIO_DIR OUT_DIR: renders the target images
// (grasp views) of every object of resources/objects.json with the simulated eye-in-hand camera:
// OUT_DIR/object_<id>.hvt at its default grasp, and OUT_DIR/object_<id>_grasp_….hvt at each
// other grasp robots[0] of a scenario of SCENARIO_DIR servos to through the camera (H2R, R2R
// receiver; vision/object_targets.hpp). Run at build time; the task's camera servo loads them.
#include <QDir>
#include <QString>
#include <QStringList>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "app/config/object_database.hpp"
#include "app/config/scenario_file.hpp"
#include "app/vision/eye_in_hand.hpp"
#include "app/vision/object_targets.hpp"
#include "drivers/sim_camera/target_capture.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: handover_make_object_targets OBJECTS_JSON SCENARIO_DIR OUT_DIR\n";
    return 2;
  }
  try {
    using namespace handover;
    const auto database = app::ObjectDatabase::load(QString::fromLocal8Bit(argv[1]));
    const QDir scenarioDir(QString::fromLocal8Bit(argv[2]));
    if (!scenarioDir.exists()) {
      throw std::runtime_error(std::string(argv[2]) + ": no such scenario folder");
    }
    std::vector<drivers::sim::ScenarioSpec> scenarios;
    for (const QString& file :
         scenarioDir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
      scenarios.push_back(app::loadScenario(scenarioDir.absoluteFilePath(file), database));
    }
    const std::filesystem::path dir(argv[3]);
    std::filesystem::create_directories(dir);
    const Eigen::Isometry3d gMc = app::gripperFromCamera();
    for (const app::ObjectSpec& object : database.objects()) {
      const Eigen::Vector3d size(object.size[0], object.size[1], object.size[2]);
      const drivers::sim::Vector2 defaultGrasp(-object.graspToCog[0], -object.graspToCog[1]);
      const std::vector<app::TargetGrasp> grasps =
          app::renderedTargetGrasps(defaultGrasp, object.id, scenarios);
      for (std::size_t i = 0; i < grasps.size(); ++i) {
        const auto path = dir / (i == 0 ? app::objectTargetFileName(object.id)
                                        : app::objectTargetFileName(object.id, grasps[i]));
        drivers::writeTargetImage(
            app::simulatedObject(object.id, size), app::eyeInHandCameraConfig(),
            app::graspCameraFromObject(grasps[i].point, grasps[i].angle, gMc), path.string());
        std::cout << "wrote " << path.string() << "\n";
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "handover_make_object_targets: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
