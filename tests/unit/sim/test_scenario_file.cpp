// Scenario files: the shipped scenarios load, and every kind of bad field gets a message that
// names the file, the field, the value and what is allowed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <cmath>
#include <functional>

#include "app/config/scenario_file.hpp"
#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR, HANDOVER_TARGET_DIR

namespace handover::app {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const QDir kResources(QString::fromUtf8(HANDOVER_RESOURCE_DIR));

ObjectDatabase objects() {
  return ObjectDatabase::load(kResources.filePath(QStringLiteral("objects.json")));
}

TEST(ScenarioFile, ShippedScenariosLoad) {
  const ObjectDatabase database = objects();
  const QStringList files =
      QDir(kResources.filePath(QStringLiteral("scenarios"))).entryList({QStringLiteral("*.json")});
  ASSERT_GE(files.size(), 4);
  for (const QString& file : files) {
    const auto spec =
        loadScenario(kResources.filePath(QStringLiteral("scenarios/") + file), database);
    EXPECT_FALSE(spec.robots.empty()) << file.toStdString();
  }
  const auto a = loadScenario(
      kResources.filePath(QStringLiteral("scenarios/h2r_r2h_object_A.json")), database);
  EXPECT_EQ(a.task, drivers::sim::TaskKind::H2RThenR2H);
  EXPECT_DOUBLE_EQ(a.object.mass, 0.29);
  EXPECT_DOUBLE_EQ(a.robots[0].pad.friction, 0.85);
  EXPECT_EQ(a.receiver.shares.size(), 2u);
  EXPECT_EQ(a.receiver.withdrawals.size(), 1u);
  EXPECT_TRUE(a.receiver.pull.upward);
  EXPECT_DOUBLE_EQ(a.giver.contactDiscountTime, 0.1);
  const auto r2r =
      loadScenario(kResources.filePath(QStringLiteral("scenarios/r2r_object_C.json")), database);
  ASSERT_EQ(r2r.robots.size(), 2u);
  EXPECT_DOUBLE_EQ(r2r.robots[1].pad.friction, 0.65);  // SIA5F fingertips on C
  EXPECT_DOUBLE_EQ(r2r.robots[1].pad.radiusScale, 4.8e-3);
  // The receiver's first grasp is 4 cm from the CoG; after its 2.5 cm slide it holds ≈ 1.7 cm
  // from it.
  EXPECT_NEAR(std::abs(r2r.robots[0].graspPoint.x()), 0.04, 1e-12);
}

// Issue 12's world ≠ model cases: H2R+R2H of A, B, C with one pad property of the plant off the
// controller's belief (μ ±15 %, δ ±10 %, β_a ×0.5 and ×2); the belief stays objects.json's.
TEST(ScenarioFile, RobustnessScenariosChangeOnePlantPropertyEach) {
  const ObjectDatabase database = objects();
  const QDir folder(kResources.filePath(QStringLiteral("scenarios/robustness")));
  // The 18 H2R → R2H cases (A/B/C × property); the r2r_* worlds below.
  const QStringList files = folder.entryList({QStringLiteral("[ABC]_*.json")});
  ASSERT_EQ(files.size(), 18);
  for (const QString& file : files) {
    const auto spec = loadScenario(folder.filePath(file), database);
    const std::string name = file.toStdString();
    ASSERT_EQ(spec.robots.size(), 1u) << name;
    const auto& pad = spec.robots[0].pad;
    const auto& belief = spec.robots[0].belief;
    const double mu = pad.friction / belief.mu;
    const double delta = pad.radiusScale / belief.delta;
    const double viscous = pad.viscousPerArea / belief.viscousPerArea;
    const int changed = (std::abs(mu - 1.0) > 1e-6) + (std::abs(delta - 1.0) > 1e-6) +
                        (std::abs(viscous - 1.0) > 1e-6);
    EXPECT_EQ(changed, 1) << name;
    // The file's name says which property and by how much.
    const struct {
      const char* tag;
      double factor;
      double actual;
    } cases[] = {{"mu_minus15", 0.85, mu},       {"mu_plus15", 1.15, mu},
                 {"delta_minus10", 0.9, delta},  {"delta_plus10", 1.1, delta},
                 {"viscous_x0.5", 0.5, viscous}, {"viscous_x2", 2.0, viscous}};
    int named = 0;
    for (const auto& c : cases) {
      if (!file.contains(QString::fromUtf8(c.tag))) continue;
      ++named;
      EXPECT_NEAR(c.actual, c.factor, 1e-5) << name;
    }
    EXPECT_EQ(named, 1) << name;
  }
}

// The R2R worlds of docs/method.md §9.4: the shipped R2R with one plant property of the giver
// changed, named in the file (pads_2e8: the SIA5F pads' bristle stiffness 2e8 N/m³).
TEST(ScenarioFile, RobustnessR2rWorldsChangeTheGiversPads) {
  const ObjectDatabase database = objects();
  const QDir folder(kResources.filePath(QStringLiteral("scenarios/robustness")));
  const QStringList files = folder.entryList({QStringLiteral("r2r_*.json")});
  ASSERT_FALSE(files.isEmpty());
  const auto shipped =
      loadScenario(kResources.filePath(QStringLiteral("scenarios/r2r_object_C.json")), database);
  for (const QString& file : files) {
    const auto spec = loadScenario(folder.filePath(file), database);
    const std::string name = file.toStdString();
    ASSERT_EQ(spec.task, drivers::sim::TaskKind::R2R) << name;
    ASSERT_EQ(spec.robots.size(), 2u) << name;
    EXPECT_EQ(spec.robots[0].pad.bristleStiffnessPerArea,
              shipped.robots[0].pad.bristleStiffnessPerArea)
        << name;
    if (file.contains(QStringLiteral("pads_2e8"))) {
      EXPECT_EQ(spec.robots[1].pad.bristleStiffnessPerArea, 2e8) << name;
    }
    EXPECT_GT(spec.robots[1].pad.bristleStiffnessPerArea,
              shipped.robots[1].pad.bristleStiffnessPerArea)  // stiffer than δ makes them
        << name;
  }
}

// The controller's belief comes from objects.json; the plant's pad is the belief unless the
// scenario overrides it, and where the entry has a constant σ1 the plant's β_a is the one for
// which Eq. 11 gives that σ1 at the scenario's grip (docs/method.md §9.1, §9.2).
TEST(ScenarioFile, PlantFrictionIsTheWorldsOwnAndMayDifferFromTheBelief) {
  const ObjectDatabase database = objects();
  const auto r2r =
      loadScenario(kResources.filePath(QStringLiteral("scenarios/r2r_object_C.json")), database);
  const drivers::sim::RobotSpec& iiwa = r2r.robots[0];
  const drivers::sim::RobotSpec& sia5f = r2r.robots[1];
  EXPECT_DOUBLE_EQ(iiwa.belief.mu, 0.57);
  EXPECT_DOUBLE_EQ(iiwa.belief.sigma1, 0.0);  // Eq. 11 with β_a
  EXPECT_DOUBLE_EQ(iiwa.pad.viscousPerArea, 2.61e8);
  EXPECT_DOUBLE_EQ(sia5f.belief.viscousPerArea, 4.61e8);
  EXPECT_DOUBLE_EQ(sia5f.belief.sigma1, 0.02);
  // σ1 = β_a·π·ρ⁴/2 with ρ = δ·(11 N / 2)^γ: β_a ≈ 4.3e6 N·s/m³.
  const double rho = 4.8e-3 * std::pow(5.5, 0.254);
  EXPECT_NEAR(sia5f.pad.viscousPerArea, 0.02 / (0.5 * M_PI * std::pow(rho, 4.0)), 1.0);
  EXPECT_NEAR(sia5f.pad.viscousPerArea, 4.3e6, 0.2e6);
  EXPECT_DOUBLE_EQ(sia5f.pad.viscousSaturation, 1.2);
  // The SIA5F pad's own stiffness per area, from its δ (thin layer: K ∝ R/δ⁴, (4.8/1.83)⁴ ≈ 47
  // times softer than the iiwa's, whose pad keeps the plant's default).
  EXPECT_NEAR(sia5f.pad.bristleStiffnessPerArea, 5e9 / std::pow(4.8 / 1.83, 4.0), 1.0);
  EXPECT_NEAR(sia5f.pad.bristleStiffnessPerArea, 1.06e8, 0.01e8);
  EXPECT_DOUBLE_EQ(iiwa.pad.bristleStiffnessPerArea,
                   drivers::sim::PadProperties{}.bristleStiffnessPerArea);

  // A scenario's pad overrides the world's μ, δ, β_a and the saturation; the belief stays.
  QFile source(kResources.filePath(QStringLiteral("scenarios/h2r_r2h_object_A.json")));
  ASSERT_TRUE(source.open(QIODevice::ReadOnly));
  QJsonObject root = QJsonDocument::fromJson(source.readAll()).object();
  QJsonArray robots = root["robots"].toArray();
  QJsonObject robot = robots[0].toObject();
  robot["pad"] = QJsonObject{{"friction", 0.72},
                             {"delta", 2.0e-3},
                             {"viscous_per_area", 1.7e8},
                             {"viscous_saturation", 0.0}};
  robots[0] = robot;
  root["robots"] = robots;
  const auto spec = loadScenario(root, QStringLiteral("inline"), database);
  EXPECT_DOUBLE_EQ(spec.robots[0].pad.friction, 0.72);
  EXPECT_DOUBLE_EQ(spec.robots[0].pad.radiusScale, 2.0e-3);
  EXPECT_DOUBLE_EQ(spec.robots[0].pad.viscousPerArea, 1.7e8);
  EXPECT_DOUBLE_EQ(spec.robots[0].pad.viscousSaturation, 0.0);
  EXPECT_DOUBLE_EQ(spec.robots[0].belief.mu, 0.85);
  EXPECT_DOUBLE_EQ(spec.robots[0].belief.delta, 1.83e-3);
  EXPECT_DOUBLE_EQ(spec.robots[0].belief.viscousPerArea, 3.47e8);
}

class ScenarioErrors : public ::testing::Test {
 protected:
  std::string errorOf(const std::function<void(QJsonObject&)>& edit) {
    QFile source(kResources.filePath(QStringLiteral("scenarios/h2r_r2h_object_A.json")));
    EXPECT_TRUE(source.open(QIODevice::ReadOnly));
    QJsonObject root = QJsonDocument::fromJson(source.readAll()).object();
    edit(root);
    const QString path = directory_.filePath(QStringLiteral("scenario.json"));
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(QJsonDocument(root).toJson());
    file.close();
    try {
      loadScenario(path, objects());
    } catch (const ConfigError& error) {
      return error.what();
    }
    return "(no error)";
  }
  QTemporaryDir directory_;
};

QJsonObject robot0(const QJsonObject& root) {
  return root["robots"].toArray()[0].toObject();
}
void setRobot0(QJsonObject& root, const QJsonObject& robot) {
  QJsonArray robots = root["robots"].toArray();
  robots[0] = robot;
  root["robots"] = robots;
}

TEST_F(ScenarioErrors, EveryBadFieldIsNamed) {
  EXPECT_THAT(
      errorOf([](QJsonObject& r) { r["durtion"] = 3; }),
      AllOf(HasSubstr("scenario.json"), HasSubstr("durtion"), HasSubstr("not a known field")));
  EXPECT_THAT(errorOf([](QJsonObject& r) { r.remove("task"); }),
              AllOf(HasSubstr("task"), HasSubstr("missing")));
  EXPECT_THAT(errorOf([](QJsonObject& r) { r["task"] = "juggle"; }),
              AllOf(HasSubstr("\"juggle\""), HasSubstr("\"r2r\"")));
  EXPECT_THAT(errorOf([](QJsonObject& r) { r["duration"] = "long"; }),
              AllOf(HasSubstr("duration"), HasSubstr("expected a number")));
  EXPECT_THAT(errorOf([](QJsonObject& r) { r["duration"] = -1; }),
              AllOf(HasSubstr("duration"), HasSubstr("out of range"), HasSubstr("[0.1, 3600]")));
  EXPECT_THAT(errorOf([](QJsonObject& r) { r["object"] = "Z"; }),
              AllOf(HasSubstr("\"Z\""), HasSubstr("A, B, C, D, E")));
  EXPECT_THAT(
      errorOf([](QJsonObject& r) {
        QJsonObject robot = robot0(r);
        robot["robot"] = "sia5f";  // object A has no SIA5F friction entry
        setRobot0(r, robot);
      }),
      AllOf(HasSubstr("robots[0].robot"), HasSubstr("no friction entry"), HasSubstr("iiwa")));
  EXPECT_THAT(
      errorOf([](QJsonObject& r) {
        QJsonObject robot = robot0(r);
        QJsonObject sensor = robot["sensor"].toObject();
        sensor["force_noise"] = 9.0;
        robot["sensor"] = sensor;
        setRobot0(r, robot);
      }),
      AllOf(HasSubstr("robots[0].sensor.force_noise"), HasSubstr("9"), HasSubstr("[0, 5]")));
  EXPECT_THAT(errorOf([](QJsonObject& r) {
                QJsonObject robot = robot0(r);
                robot["pad"] = QJsonObject{{"friction", 5.0}};
                setRobot0(r, robot);
              }),
              AllOf(HasSubstr("robots[0].pad.friction"), HasSubstr("[0.01, 3]")));
  EXPECT_THAT(errorOf([](QJsonObject& r) {
                QJsonObject robot = robot0(r);
                robot["pad"] = QJsonObject{{"mu", 0.5}};
                setRobot0(r, robot);
              }),
              AllOf(HasSubstr("robots[0].pad"), HasSubstr("mu"), HasSubstr("not a known field")));
  EXPECT_THAT(errorOf([](QJsonObject& r) {
                QJsonObject robot = robot0(r);
                robot["grasp_point"] = QJsonArray{0.0, 0.5};
                setRobot0(r, robot);
              }),
              AllOf(HasSubstr("robots[0].grasp_point"), HasSubstr("outside the object")));
  // A partner's hand, and a touch, must be on the object too (object A: 0.065 × 0.2 m).
  EXPECT_THAT(errorOf([](QJsonObject& r) {
                QJsonObject giver = r["human_giver"].toObject();
                giver["hand_point"] = QJsonArray{0.0, -0.3};
                r["human_giver"] = giver;
              }),
              AllOf(HasSubstr("human_giver.hand_point"), HasSubstr("(0, -0.3)"),
                    HasSubstr("outside the object"), HasSubstr("|y| ≤ 0.1 m")));
  EXPECT_THAT(errorOf([](QJsonObject& r) {
                QJsonObject receiver = r["human_receiver"].toObject();
                receiver["hand_point"] = QJsonArray{0.05, 0.0};
                r["human_receiver"] = receiver;
              }),
              AllOf(HasSubstr("human_receiver.hand_point"), HasSubstr("outside the object"),
                    HasSubstr("|x| ≤ 0.0325")));
  EXPECT_THAT(errorOf([](QJsonObject& r) {
                QJsonObject receiver = r["human_receiver"].toObject();
                QJsonArray touches = receiver["touches"].toArray();
                QJsonObject touch = touches[0].toObject();
                touch["point"] = QJsonArray{0.0, 0.15};
                touches[0] = touch;
                receiver["touches"] = touches;
                r["human_receiver"] = receiver;
              }),
              AllOf(HasSubstr("human_receiver.touches[0].point"), HasSubstr("outside the object")));
  EXPECT_THAT(errorOf([](QJsonObject& r) {
                QJsonArray robots = r["robots"].toArray();
                robots.append(robots[0]);
                r["robots"] = robots;
              }),
              AllOf(HasSubstr("robots"), HasSubstr("needs 1")));
  EXPECT_THAT(errorOf([](QJsonObject& r) {
                QJsonObject giver = r["human_giver"].toObject();
                giver["contact_discount_time"] = 2.0;
                r["human_giver"] = giver;
              }),
              AllOf(HasSubstr("human_giver.contact_discount_time"), HasSubstr("[0, 1]")));
  EXPECT_THAT(errorOf([](QJsonObject& r) { r.remove("human_giver"); }),
              AllOf(HasSubstr("human_giver"), HasSubstr("needs a human giver")));
  EXPECT_THAT(errorOf([](QJsonObject& r) {
                QJsonObject receiver = r["human_receiver"].toObject();
                QJsonObject pull = receiver["pull"].toObject();
                pull["direction"] = "sideways";
                receiver["pull"] = pull;
                r["human_receiver"] = receiver;
              }),
              AllOf(HasSubstr("human_receiver.pull.direction"), HasSubstr("\"up\" or \"out\"")));
  EXPECT_THAT(errorOf([](QJsonObject& r) {
                QJsonObject receiver = r["human_receiver"].toObject();
                QJsonArray shares = receiver["shares"].toArray();
                QJsonObject share = shares[0].toObject();
                share["time"] = 100.0;  // after the end of the scenario
                shares[0] = share;
                receiver["shares"] = shares;
                r["human_receiver"] = receiver;
              }),
              AllOf(HasSubstr("human_receiver.shares[0].time"), HasSubstr("[0, 60]")));
  EXPECT_THAT(errorOf([](QJsonObject& r) { r["version"] = 7; }),
              AllOf(HasSubstr("version"), HasSubstr("not supported")));
}

}  // namespace
}  // namespace handover::app
