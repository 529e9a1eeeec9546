// The grasp plant: an object held above its true minimum grip does not slip, below it slips in
// the direction of the load, with the grip opened it falls; friction creates no energy; the run
// is deterministic per seed; and the 1 ms step agrees with a 4× finer one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "drivers/sim/sim_world.hpp"

namespace handover::drivers::sim {
namespace {

constexpr double kTick = 0.002;

// Object A held by one robot, gripped off-centre so gravity loads the contact with both a
// tangential force and a torsion.
ScenarioSpec heldObject(double grip, Vector2 graspPoint = Vector2(0.012, 0.03)) {
  ScenarioSpec s;
  s.task = TaskKind::R2H;
  RobotSpec robot;
  robot.startsHolding = true;
  robot.initialGrip = grip;
  robot.graspPoint = graspPoint;
  robot.sensor.forceNoise = 0.0;
  robot.sensor.torqueNoise = 0.0;
  s.robots.push_back(robot);
  return s;
}

// The plant's own minimum grip (sum of both fingers) for the static load of `spec`, measured
// with a grip firm enough that the object does not move (slipping would swing the centre of
// gravity under the grasp and change the load).
double trueMinimumGrip(ScenarioSpec spec) {
  spec.robots[0].initialGrip = 60.0;
  spec.robots[0].gripper.maxForce = 80.0;
  SimWorld world(spec);
  world.step(0.5);  // let the bristles take the load
  const GripperBody& body = world.plant().gripper(0);
  return 2.0 * body.pads[0].minimumNormalForce(body.pads[0].fingertipLoad());
}

double runFor(SimWorld& world, double seconds) {
  const int ticks = static_cast<int>(std::lround(seconds / kTick));
  for (int i = 0; i < ticks; ++i) world.step(kTick);
  return world.time();
}

TEST(SimPlant, HeldAboveTheTrueMinimumDoesNotSlip) {
  const double minimum = trueMinimumGrip(heldObject(6.0));
  ASSERT_GT(minimum, 3.35);  // more than W/μ: the torsion needs grip too
  SimWorld world(heldObject(1.3 * minimum));
  // The pads first twist and shear elastically under the load (presliding, about 0.8° here);
  // that settles within two seconds. Drift is what comes after.
  runFor(world, 2.0);
  const PlanarPose start = world.truth().objectPose;
  runFor(world, 10.0);
  const PlanarPose end = world.truth().objectPose;
  EXPECT_LT((end.position - start.position).norm(), 1e-4);           // < 0.1 mm
  EXPECT_LT(std::abs(end.angle - start.angle) * 180.0 / M_PI, 0.1);  // < 0.1°
  EXPECT_FALSE(world.truth().dropped);
}

TEST(SimPlant, HeldBelowTheTrueMinimumSlipsInTheDirectionOfTheLoad) {
  const double minimum = trueMinimumGrip(heldObject(6.0));
  SimWorld world(heldObject(0.6 * minimum));
  runFor(world, 0.5);
  const PlanarPose start = world.truth().objectPose;
  runFor(world, 10.0);
  const PlanarPose end = world.truth().objectPose;
  // Gravity pulls the CoG down and, with the CoG to the right of the grasp... the CoG is at
  // −graspPoint from the grasp: left of it, so gravity turns the object counter-clockwise.
  EXPECT_LT(end.position.y() - start.position.y(), -5e-4);
  EXPECT_GT(end.angle - start.angle, 0.5 * M_PI / 180.0);
  EXPECT_GT(std::abs(world.truth().robots[0].slip.angular), 0.0);
}

TEST(SimPlant, WithTheGripOpenedTheObjectFalls) {
  SimWorld world(heldObject(8.0));
  runFor(world, 0.3);
  const double height = world.truth().objectPose.position.y();
  GripperCommand open;
  open.kind = GripperCommand::Kind::Open;
  world.gripper(0).command(open);
  double released = -1.0;
  for (int i = 0; i < 500 && !world.truth().dropped; ++i) {
    world.step(kTick);
    if (released < 0.0 && world.truth().robots[0].gripForce == 0.0) released = world.time();
  }
  ASSERT_GT(released, 0.0);
  EXPECT_LT(released - 0.3, 0.1);  // the fingers let go within the command period and travel
  EXPECT_TRUE(world.truth().dropped);
  // Free fall after the release: 0.3 m takes √(2·0.3/g) ≈ 0.25 s.
  EXPECT_NEAR(world.time() - released, std::sqrt(2.0 * SimWorld::kFloorDrop / kGravity), 0.03);
  EXPECT_LT(world.truth().objectPose.position.y(),
            world.scenario().objectStart.y() - SimWorld::kFloorDrop + 1e-9);
  EXPECT_LT(world.truth().objectPose.position.y(), height);
}

// Steps the plant `steps` times and counts the steps after which the mechanical energy is higher
// than before it.
int energyIncreases(SimWorld& world, int steps) {
  double energy = world.plant().mechanicalEnergy();
  int increases = 0;
  for (int i = 0; i < steps; ++i) {
    world.step(world.plantStep());
    const double next = world.plant().mechanicalEnergy();
    if (next > energy + 1e-12) ++increases;
    energy = next;
  }
  return increases;
}

TEST(SimPlant, FrictionCreatesNoEnergy) {
  // Sliding and spinning in a light grip, arm still, no partner: the mechanical energy
  // (kinetic + gravity + bristles) may only go down, step by step.
  SimWorld world(heldObject(1.5, Vector2(0.0, 0.03)));
  world.plant().objectTwist().linear = Vector2(0.0, 0.004);
  world.plant().objectTwist().angular = 0.5;
  EXPECT_EQ(energyIncreases(world, 3000), 0);
}

// The same with the saturating viscous law (docs/method.md §9.2) and a fast spin, the case where
// the Newton step once fed energy in (with the law's exact tangent in its Jacobian): the empty
// bottle spinning at 3 rad/s in a 20 N grip stops within a second and never gains energy.
TEST(SimPlant, FrictionWithTheSaturatingViscousLawCreatesNoEnergy) {
  ScenarioSpec spec = heldObject(20.0, Vector2(0.0, 0.03));
  spec.object.mass = 0.103;
  spec.robots[0].pad.viscousSaturation = 1.2;
  SimWorld world(spec);
  runFor(world, 0.5);
  world.plant().objectTwist().angular = 3.0;
  EXPECT_EQ(energyIncreases(world, 1000), 0);
  EXPECT_LT(std::abs(world.plant().objectTwist().angular), 0.01);
}

TEST(SimPlant, SameSeedSameRunDifferentSeedDifferentNoise) {
  auto run = [](std::uint64_t seed) {
    ScenarioSpec spec = heldObject(5.0);
    spec.seed = seed;
    spec.robots[0].sensor.forceNoise = 0.2;
    spec.robots[0].sensor.dropoutProbability = 0.05;
    SimWorld world(spec);
    std::vector<double> samples;
    for (int i = 0; i < 500; ++i) {
      world.step(kTick);
      const FingertipSample s = world.sensors(0).latest();
      samples.push_back(s.fingers[0].force.z() + 1e3 * s.sequence);
    }
    return samples;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

TEST(SimPlant, MillisecondStepAgreesWithAFinerStep) {
  // A slipping grasp is the demanding case: compare the object's path at h = 1 ms and 0.25 ms.
  auto slide = [](double h) {
    ScenarioSpec spec = heldObject(2.5);
    spec.plantStep = h;
    SimWorld world(spec);
    runFor(world, 3.0);
    return world.truth().objectPose;
  };
  const PlanarPose coarse = slide(1e-3);
  const PlanarPose fine = slide(2.5e-4);
  const double drop = 1.0 - fine.position.y();
  ASSERT_GT(drop, 1e-4);
  EXPECT_NEAR(1.0 - coarse.position.y(), drop, 0.05 * drop);
  EXPECT_NEAR(coarse.angle, fine.angle, 0.05 * std::abs(fine.angle) + 1e-6);
}

TEST(SimPlant, NewtonConvergesInFewIterations) {
  SimWorld world(heldObject(5.0));
  int worst = 0;
  for (int i = 0; i < 1000; ++i) {
    world.step(world.plantStep());
    worst = std::max(worst, world.plant().lastNewtonIterations());
  }
  EXPECT_LT(worst, GraspPlant::kMaxNewtonIterations);
  EXPECT_EQ(world.plant().unconvergedSteps(), 0u);
}

// The saturating viscous law (docs/method.md §9.2), linearised with its secant, converges only
// linearly where the elements saturate, and some steps end at the iteration limit (in the R2R run
// about 6 %). The size of their last update is kept: a light grip on a box sliding at 6 mm/s and
// spinning with the law on ends every step with a last update under 0.1 mm/s, i.e. the positions
// within ≈ 0.1 µm per 1 ms step.
TEST(SimPlant, StepsOfTheSaturatingViscousLawEndCloseToConverged) {
  ScenarioSpec spec = heldObject(1.0, Vector2(0.0, 0.03));
  spec.robots[0].pad.viscousSaturation = 1.2;
  SimWorld world(spec);
  world.plant().objectTwist().linear = Vector2(0.0, -0.006);
  world.plant().objectTwist().angular = 0.3;
  runFor(world, 4.0);
  EXPECT_GT(world.plant().unconvergedSteps(), 0u);  // the case this test is about
  EXPECT_LT(world.plant().largestUnconvergedLinearUpdate(), 1e-4);
  EXPECT_LT(world.plant().largestUnconvergedAngularUpdate(), 1e-4);
}

// A step far too long for the stiff contacts: Newton hits its iteration limit, and that is
// counted (the headless report notes it), not silent.
TEST(SimPlant, AnUnconvergedStepIsCounted) {
  SimWorld world(heldObject(5.0));
  runFor(world, 0.2);
  ASSERT_EQ(world.plant().unconvergedSteps(), 0u);
  world.plant().objectTwist().angular = 5.0;  // a violent spin meets the bristles' stiffness
  world.plant().step(0.5);
  EXPECT_EQ(world.plant().lastNewtonIterations(), GraspPlant::kMaxNewtonIterations);
  EXPECT_EQ(world.plant().unconvergedSteps(), 1u);
  EXPECT_GT(world.plant().largestUnconvergedLinearUpdate(), 0.0);  // its last update is kept
}

// The implicit step has unknowns for two compliant arms; a third is refused, not made rigid.
TEST(SimPlant, AThirdCompliantArmIsAnError) {
  GraspPlant plant(RigidObject{});
  ArmCompliance compliant;
  compliant.enabled = true;
  for (int i = 0; i < 3; ++i) plant.addGripper(PadProperties{}, 4000.0);
  plant.setCompliance(0, compliant);
  plant.setCompliance(1, compliant);
  try {
    plant.setCompliance(2, compliant);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("gripper 2 would be compliant arm number 3"),
              std::string::npos)
        << error.what();
  }
  ArmCompliance rigid;
  rigid.enabled = false;
  plant.setCompliance(0, rigid);  // rigid again: now the third may be compliant
  EXPECT_NO_THROW(plant.setCompliance(2, compliant));
}

}  // namespace
}  // namespace handover::drivers::sim
