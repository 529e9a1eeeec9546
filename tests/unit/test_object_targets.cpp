// The objects' target images (app/vision/object_targets.hpp): file names that carry the grasp,
// one target rendered for every grasp a shipped scenario's camera servo needs (the R2R receiver's
// grasp of object C among them), and the message naming the grasps there when none matches.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QDir>
#include <QStringList>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/config/object_database.hpp"
#include "app/config/scenario_file.hpp"
#include "app/vision/eye_in_hand.hpp"
#include "app/vision/object_targets.hpp"
#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR, HANDOVER_TARGET_DIR
#include "core/vision/target_image.hpp"

namespace handover::app {
namespace {

namespace sim = drivers::sim;
using ::testing::HasSubstr;

const QDir kResources(QString::fromUtf8(HANDOVER_RESOURCE_DIR));

ObjectDatabase objects() {
  return ObjectDatabase::load(kResources.filePath(QStringLiteral("objects.json")));
}

std::vector<sim::ScenarioSpec> shippedScenarios() {
  const ObjectDatabase database = objects();
  const QDir folder(kResources.filePath(QStringLiteral("scenarios")));
  std::vector<sim::ScenarioSpec> specs;
  for (const QString& file : folder.entryList({QStringLiteral("*.json")}, QDir::Files)) {
    specs.push_back(loadScenario(folder.filePath(file), database));
  }
  return specs;
}

sim::ScenarioSpec shipped(const std::string& name) {
  for (const sim::ScenarioSpec& spec : shippedScenarios()) {
    if (spec.name == name) return spec;
  }
  throw std::runtime_error("no shipped scenario " + name);
}

TEST(ObjectTargets, FileNamesCarryTheGrasp) {
  EXPECT_EQ(objectTargetFileName("C"), "object_C.hvt");
  EXPECT_EQ(objectTargetFileName("C", {sim::Vector2(-0.045, 0.0), -1.5707963}),
            "object_C_grasp_x-45.0_y0.0_a-90.00.hvt");
  // No "-0.0"; the angle wrapped to (−180°, 180°].
  EXPECT_EQ(objectTargetFileName("D", {sim::Vector2(0.01234, -1e-6), 1.5 * M_PI}),
            "object_D_grasp_x12.3_y0.0_a-90.00.hvt");
  EXPECT_TRUE(sameGrasp({sim::Vector2(-0.045, 0.0), kTargetGraspAngle},
                        {sim::Vector2(-0.0455, 0.0), kTargetGraspAngle + 5e-4}));
  EXPECT_FALSE(sameGrasp({sim::Vector2(-0.045, 0.0), kTargetGraspAngle},
                         {sim::Vector2(-0.043, 0.0), kTargetGraspAngle}));
  EXPECT_FALSE(sameGrasp({sim::Vector2(-0.045, 0.0), kTargetGraspAngle},
                         {sim::Vector2(-0.045, 0.0), kTargetGraspAngle + 0.01}));
}

TEST(ObjectTargets, RenderedGraspsAreTheDefaultAndTheShippedCameraServos) {
  const std::vector<sim::ScenarioSpec> scenarios = shippedScenarios();
  const ObjectDatabase database = objects();
  const ObjectSpec* c = database.find("C");
  ASSERT_NE(c, nullptr);
  const sim::Vector2 defaultGrasp(-c->graspToCog[0], -c->graspToCog[1]);
  const std::vector<TargetGrasp> grasps = renderedTargetGrasps(defaultGrasp, "C", scenarios);
  // Object C: the H2R scenario's grasp is the default one; the R2R receiver's is its own.
  ASSERT_EQ(grasps.size(), 2u);
  EXPECT_TRUE(sameGrasp(grasps[0], {defaultGrasp, kTargetGraspAngle}));
  EXPECT_TRUE(sameGrasp(grasps[1], {sim::Vector2(-0.04, 0.0), -1.5707963}));
  // An R2H scenario's robot starts holding: no camera servo, no target for its grasp.
  sim::ScenarioSpec r2h = shipped("r2r_object_C");
  r2h.task = sim::TaskKind::R2H;
  r2h.robots[0].graspPoint = sim::Vector2(-0.03, 0.0);
  EXPECT_EQ(renderedTargetGrasps(defaultGrasp, "C", {r2h}).size(), 1u);
}

TEST(ObjectTargets, EveryShippedCameraServoFindsItsTargetImage) {
  const std::string directory = HANDOVER_TARGET_DIR;
  int checked = 0;
  for (const sim::ScenarioSpec& spec : shippedScenarios()) {
    if (!taskServosThroughCamera(spec.task)) continue;
    const std::string path = targetImagePathFor(spec, directory);
    const std::string file = std::filesystem::path(path).filename().string();
    if (spec.task == sim::TaskKind::R2R) {
      EXPECT_EQ(file, "object_C_grasp_x-40.0_y0.0_a-90.00.hvt") << spec.name;
    } else {
      EXPECT_EQ(file, objectTargetFileName(spec.object.id)) << spec.name;
    }
    core::TargetExpectation expected;
    expected.width = eyeInHandCameraConfig().width;
    expected.height = eyeInHandCameraConfig().height;
    EXPECT_NO_THROW(core::loadTargetImage(path, expected)) << path;
    ++checked;
  }
  EXPECT_EQ(checked, 4);  // three H2R+R2H, one R2R
}

TEST(ObjectTargets, AGraspWithoutTargetNamesTheAllowedGrasps) {
  sim::ScenarioSpec spec = shipped("r2r_object_C");
  spec.robots[0].graspPoint = sim::Vector2(-0.03, 0.0);
  const std::string directory = HANDOVER_TARGET_DIR;
  try {
    targetImagePathFor(spec, directory);
    ADD_FAILURE() << "no error for a grasp without a target image";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("scenario 'r2r_object_C'"));
    EXPECT_THAT(what, HasSubstr("robots[0] grasp_point (-0.03, 0)"));
    EXPECT_THAT(what, HasSubstr(directory));
    EXPECT_THAT(what, HasSubstr("grasp_point (0, 0.02)"));  // the default grasp, −grasp_to_cog
    EXPECT_THAT(what, HasSubstr("−grasp_to_cog"));
    EXPECT_THAT(what, HasSubstr("grasp_point (-0.04, 0)"));  // the shipped R2R receiver's
    EXPECT_THAT(what, HasSubstr("object_C_grasp_x-40.0_y0.0_a-90.00.hvt"));
  }
  // A folder without target images: none allowed, said so.
  try {
    targetImagePathFor(spec, (std::filesystem::temp_directory_path() / "no_such_targets").string());
    ADD_FAILURE() << "no error for a folder without targets";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("allowed: none found"));
  }
}

}  // namespace
}  // namespace handover::app
