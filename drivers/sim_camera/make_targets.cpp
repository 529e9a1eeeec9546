// handover_make_targets OUT_DIR: renders the offline target image (grasp configuration) of every
// simulated object with the simulated camera and writes OUT_DIR/<object>.hvt.
#include <exception>
#include <filesystem>
#include <iostream>

#include "drivers/sim_camera/sim_objects.hpp"
#include "drivers/sim_camera/target_capture.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: handover_make_targets OUT_DIR\n";
    return 2;
  }
  try {
    const std::filesystem::path dir(argv[1]);
    std::filesystem::create_directories(dir);
    for (const auto& o : handover::drivers::simObjectCatalog()) {
      handover::drivers::SimCameraConfig config;
      config.seed = 4242;
      const auto path = dir / (o.object.id + ".hvt");
      handover::drivers::writeTargetImage(o.object, config, o.graspPose, path.string());
      std::cout << "wrote " << path.string() << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "handover_make_targets: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
