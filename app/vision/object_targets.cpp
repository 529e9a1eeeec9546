// The objects' target images: file names that carry their grasp, the grasps the build renders,
// finding the target of robots[0]'s grasp in a target folder.
#include "app/vision/object_targets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "app/config/json_fields.hpp"

namespace handover::app {
namespace {

namespace sim = drivers::sim;

constexpr double kGraspPointTolerance = 1e-3;  // m
constexpr double kGraspAngleTolerance = 1e-3;  // rad

// Rounded to `step`, without a "-0".
double rounded(double value, double step) {
  const double r = std::round(value / step) * step;
  return r == 0.0 ? 0.0 : r;
}

std::string formatted(double value) {
  return formatNumber(value).toStdString();
}

std::string describe(const TargetGrasp& grasp) {
  return "grasp_point (" + formatted(grasp.point.x()) + ", " + formatted(grasp.point.y()) +
         ") / grasp_angle " + formatted(grasp.angle);
}

// The grasp of an "object_<id>_grasp_…" file name; false for any other name.
bool parseGraspFileName(const std::string& id, const std::string& name, TargetGrasp& grasp) {
  const std::string prefix = "object_" + id + "_grasp_";
  if (name.rfind(prefix, 0) != 0) return false;
  double x = 0.0, y = 0.0, degrees = 0.0;
  int end = 0;
  if (std::sscanf(name.c_str() + prefix.size(), "x%lf_y%lf_a%lf.hvt%n", &x, &y, &degrees, &end) !=
          3 ||
      prefix.size() + static_cast<std::size_t>(end) != name.size()) {
    return false;
  }
  grasp.point = sim::Vector2(1e-3 * x, 1e-3 * y);
  grasp.angle = degrees * M_PI / 180.0;
  return std::isfinite(grasp.point.x()) && std::isfinite(grasp.point.y()) &&
         std::isfinite(grasp.angle);
}

}  // namespace

bool sameGrasp(const TargetGrasp& a, const TargetGrasp& b) {
  return (a.point - b.point).norm() <= kGraspPointTolerance &&
         std::abs(std::remainder(a.angle - b.angle, 2.0 * M_PI)) <= kGraspAngleTolerance;
}

std::string objectTargetFileName(const std::string& id) {
  return "object_" + id + ".hvt";
}

std::string objectTargetFileName(const std::string& id, const TargetGrasp& grasp) {
  char suffix[96];
  std::snprintf(suffix, sizeof suffix, "_grasp_x%.1f_y%.1f_a%.2f.hvt",
                rounded(1e3 * grasp.point.x(), 0.1), rounded(1e3 * grasp.point.y(), 0.1),
                rounded(std::remainder(grasp.angle, 2.0 * M_PI) * 180.0 / M_PI, 0.01));
  return "object_" + id + suffix;
}

bool taskServosThroughCamera(sim::TaskKind task) {
  return task != sim::TaskKind::R2H;
}

std::vector<TargetGrasp> renderedTargetGrasps(const sim::Vector2& defaultGraspPoint,
                                              const std::string& object,
                                              const std::vector<sim::ScenarioSpec>& scenarios) {
  std::vector<TargetGrasp> grasps{{defaultGraspPoint, kTargetGraspAngle}};
  for (const sim::ScenarioSpec& scenario : scenarios) {
    if (scenario.object.id != object || scenario.robots.empty() ||
        !taskServosThroughCamera(scenario.task)) {
      continue;
    }
    const TargetGrasp grasp{scenario.robots.front().graspPoint, scenario.robots.front().graspAngle};
    const bool known = std::any_of(grasps.begin(), grasps.end(),
                                   [&](const TargetGrasp& g) { return sameGrasp(g, grasp); });
    if (!known) grasps.push_back(grasp);
  }
  return grasps;
}

std::string targetImagePathFor(const sim::ScenarioSpec& scenario, const std::string& directory) {
  const std::string& id = scenario.object.id;
  const TargetGrasp defaultGrasp{-scenario.object.graspToCog, kTargetGraspAngle};
  const TargetGrasp wanted{scenario.robots.front().graspPoint, scenario.robots.front().graspAngle};
  // The default grasp's file as before (loadTargetImage names it when it is missing).
  if (sameGrasp(wanted, defaultGrasp)) return directory + "/" + objectTargetFileName(id);

  // The target images of the object in the folder, by file name (a listing has no order).
  std::vector<std::pair<std::string, TargetGrasp>> available;
  std::error_code error;
  for (std::filesystem::directory_iterator it(directory, error), end; !error && it != end;
       it.increment(error)) {
    const std::string name = it->path().filename().string();
    TargetGrasp grasp;
    if (name == objectTargetFileName(id)) {
      available.emplace_back(name, defaultGrasp);
    } else if (parseGraspFileName(id, name, grasp)) {
      available.emplace_back(name, grasp);
    }
  }
  std::sort(available.begin(), available.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [name, grasp] : available) {
    if (sameGrasp(grasp, wanted)) return directory + "/" + name;
  }
  std::string allowed;
  for (const auto& [name, grasp] : available) {
    allowed += (allowed.empty() ? "" : "; ") + describe(grasp) +
               (name == objectTargetFileName(id) ? " (−grasp_to_cog, the default grasp)" : "") +
               " in " + name;
  }
  throw std::invalid_argument(
      "scenario '" + scenario.name + "': robots[0] " + describe(wanted) +
      " has no target image of object " + id + " in " + directory +
      " (the eye-in-hand camera servos to the view from that grasp); allowed: " +
      (allowed.empty() ? std::string("none found") : allowed) +
      ". The build renders each object's default grasp and robots[0]'s grasp of every shipped "
      "H2R and R2R scenario (handover_make_object_targets)");
}

}  // namespace handover::app
