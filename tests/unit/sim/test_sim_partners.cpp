// The partners of the simulated world: the human giver lets go only after feeling the robot's
// cue, with its reaction time; the human receiver shares, withdraws, shares again and pulls, and
// holds the object once the robot opens; touches push without grasping.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "drivers/sim/sim_world.hpp"

namespace handover::drivers::sim {
namespace {

constexpr double kTick = 0.002;

void runUntil(SimWorld& world, double t) {
  while (world.time() < t - 1e-9) world.step(kTick);
}

// The robot's cue: a relative arm motion away from the giver (plane x).
ArmCommand moveBackBy(double distance, double duration) {
  ArmCommand c;
  c.kind = ArmCommand::Kind::RelativeMotion;
  c.displacement = Eigen::Vector3d(-distance, 0.0, 0.0);
  c.duration = duration;
  c.motionId = 1;
  return c;
}

GripperCommand gripWith(double force) {
  GripperCommand c;
  c.kind = GripperCommand::Kind::Force;
  c.forceReference = force;
  return c;
}

TEST(SimHumanGiver, LetsGoAfterFeelingTheMoveBackCue) {
  ScenarioSpec spec;
  spec.task = TaskKind::H2R;
  spec.seed = 3;
  RobotSpec robot;  // fingers open around the grasp point
  robot.graspPoint = Vector2(0.0, 0.03);
  spec.robots.push_back(robot);
  spec.giver.enabled = true;
  SimWorld world(spec);
  runUntil(world, 0.5);
  EXPECT_EQ(world.giver()->phase(), HumanGiver::Phase::Presenting);
  EXPECT_FALSE(world.truth().dropped);
  world.gripper(0).command(gripWith(6.0));
  runUntil(world, 2.0);
  ASSERT_EQ(world.giver()->phase(), HumanGiver::Phase::Sharing);  // no cue yet: it waits
  EXPECT_NEAR(world.truth().robots[0].gripForce, 6.0, 0.3);
  // The robot's cue: a short move back, away from the giver.
  world.arm(0).command(moveBackBy(0.015, 0.25));
  const double cueSent = world.time();
  runUntil(world, 4.0);
  ASSERT_GT(world.giver()->cueTime(), cueSent);
  EXPECT_LT(world.giver()->cueTime() - cueSent, 0.2);
  const double reaction = world.giver()->releaseTime() - world.giver()->cueTime();
  EXPECT_GT(reaction, 0.08);
  EXPECT_LT(reaction, 0.5);
  EXPECT_EQ(world.giver()->phase(), HumanGiver::Phase::Gone);
  EXPECT_FALSE(world.truth().dropped);
  // The robot now carries the whole weight: the fingertips feel it along grasp x (down).
  const auto& wrench = world.truth().robots[0].fingertipWrench;
  EXPECT_NEAR(wrench[0].force.x() - wrench[1].force.x(), 0.29 * kGravity, 0.05);
}

// While its fingers open, the giver's hand lets go of its arm's spring and damping with its grip
// (a hand's stiffness grows linearly with its grip): halfway through the opening it has half of
// each; then it is gone and the robot holds the object.
TEST(SimHumanGiver, LetsGoOfItsStiffnessWithItsGrip) {
  ScenarioSpec spec;
  spec.task = TaskKind::H2R;
  spec.seed = 3;
  RobotSpec robot;
  robot.graspPoint = Vector2(0.0, 0.03);
  spec.robots.push_back(robot);
  spec.giver.enabled = true;
  SimWorld world(spec);
  world.gripper(0).command(gripWith(6.0));
  runUntil(world, 2.0);
  const HandGrasp held = world.plant().hand(0);
  ASSERT_TRUE(held.active);
  world.arm(0).command(moveBackBy(0.005, 0.1));
  while (world.giver()->phase() != HumanGiver::Phase::Releasing && world.time() < 4.0) {
    world.step(kTick);
  }
  ASSERT_EQ(world.giver()->phase(), HumanGiver::Phase::Releasing);
  const double opening = spec.giver.releaseDuration;
  const double start = world.giver()->releaseTime();
  runUntil(world, start + 0.5 * opening);
  const HandGrasp& hand = world.plant().hand(0);
  const double left = hand.gripForce / spec.giver.gripForce;
  EXPECT_NEAR(left, 0.5, 2.0 * kTick / opening);
  EXPECT_NEAR(hand.stiffness, left * held.stiffness, 1e-9);
  EXPECT_NEAR(hand.damping, left * held.damping, 1e-9);
  EXPECT_NEAR(hand.rotationalStiffness, left * held.rotationalStiffness, 1e-9);
  EXPECT_NEAR(hand.rotationalDamping, left * held.rotationalDamping, 1e-9);
  runUntil(world, start + opening + 2.0 * kTick);
  EXPECT_EQ(world.giver()->phase(), HumanGiver::Phase::Gone);
  EXPECT_FALSE(world.truth().dropped);
}

TEST(SimHumanGiver, NeverLetsGoWithoutACue) {
  ScenarioSpec spec;
  spec.task = TaskKind::H2R;
  RobotSpec robot;
  robot.graspPoint = Vector2(0.0, 0.03);
  spec.robots.push_back(robot);
  spec.giver.enabled = true;
  spec.giver.tremorAmplitude = 0.001;
  SimWorld world(spec);
  world.gripper(0).command(gripWith(6.0));
  runUntil(world, 8.0);
  EXPECT_EQ(world.giver()->phase(), HumanGiver::Phase::Sharing);
  EXPECT_LT(world.giver()->cueTime(), 0.0);
}

ScenarioSpec robotPresents() {
  ScenarioSpec spec;
  spec.task = TaskKind::R2H;
  RobotSpec robot;
  robot.startsHolding = true;
  robot.initialGrip = 6.0;
  robot.graspPoint = Vector2(0.0, 0.03);
  spec.robots.push_back(robot);
  spec.receiver.enabled = true;
  spec.receiver.touches.push_back(TouchEvent{0.5, Vector2(0.8, 0.0), 0.2, Vector2(0.0, -0.05)});
  spec.receiver.shares.push_back(ShareEvent{1.0, 0.6, 0.3});
  spec.receiver.withdrawals.push_back(3.0);
  spec.receiver.shares.push_back(ShareEvent{4.0, 0.6, 0.3});
  spec.receiver.pull = PullEvent{5.0, true, 2.0, 0.3, 0.1};
  return spec;
}

TEST(SimHumanReceiver, TouchesSharesWithdrawsSharesAgainAndPulls) {
  SimWorld world(robotPresents());
  const double weight = 0.29 * kGravity;
  runUntil(world, 0.6);
  EXPECT_EQ(world.receiver()->phase(), HumanReceiver::Phase::Touching);
  EXPECT_GT(world.plant().push().force.norm(), 0.3);
  EXPECT_DOUBLE_EQ(world.truth().receiverHandForce, 0.0);  // a touch does not grasp
  runUntil(world, 2.5);
  EXPECT_EQ(world.receiver()->phase(), HumanReceiver::Phase::Sharing);
  EXPECT_NEAR(world.truth().receiverHandForce, 0.6 * weight, 0.15 * weight);
  // The robot feels the lighter load: its fingertips carry the rest.
  const auto& sharing = world.truth().robots[0].fingertipWrench;
  EXPECT_NEAR(sharing[0].force.x() - sharing[1].force.x(), 0.4 * weight, 0.15 * weight);
  runUntil(world, 3.5);
  EXPECT_EQ(world.receiver()->phase(), HumanReceiver::Phase::Withdrawn);
  EXPECT_DOUBLE_EQ(world.truth().receiverHandForce, 0.0);
  runUntil(world, 5.6);
  EXPECT_EQ(world.receiver()->phase(), HumanReceiver::Phase::Pulling);
  // Pulling up: the hand lifts more than the whole weight, so the load on the robot reverses.
  const auto& pulling = world.truth().robots[0].fingertipWrench;
  EXPECT_LT(pulling[0].force.x() - pulling[1].force.x(), -0.5);
  // The robot opens: the receiver keeps the object and carries it away.
  GripperCommand open;
  open.kind = GripperCommand::Kind::Open;
  world.gripper(0).command(open);
  const double heightAtRelease = world.truth().objectPose.position.y();
  runUntil(world, 7.5);
  EXPECT_EQ(world.receiver()->phase(), HumanReceiver::Phase::Holding);
  EXPECT_FALSE(world.truth().dropped);
  EXPECT_DOUBLE_EQ(world.truth().robots[0].gripForce, 0.0);
  EXPECT_GT(world.truth().objectPose.position.y(), heightAtRelease + 0.02);
}

// The receiver carries what it means to while the robot still holds the object: its share, then
// the whole weight before it pulls out of the gripper. Its hand is a 300 N/m spring against the
// robot's 3000 N/m arm, so without load regulation it carries ≈ 9 % less (docs/method.md §8's
// premature release is judged at 90 %).
TEST(SimHumanReceiver, CarriesTheLoadItMeansToWhileTheRobotHolds) {
  auto supportWhile = [](double regulationTime) {
    ScenarioSpec spec = robotPresents();
    spec.receiver.touches.clear();
    spec.receiver.withdrawals.clear();
    spec.receiver.shares.resize(1);
    spec.receiver.pull = PullEvent{3.0, false, 2.0, 0.6, 0.1};  // out: takes the weight, pulls
    spec.receiver.loadRegulationTime = regulationTime;
    SimWorld world(spec);
    world.gripper(0).command(gripWith(6.0));
    const int hand = 0;  // the plant's only hand (no giver in this scenario)
    runUntil(world, 2.9);
    EXPECT_EQ(world.receiver()->phase(), HumanReceiver::Phase::Sharing);
    const double sharing = world.plant().hand(hand).force.y();
    runUntil(world, 3.55);  // the weight taken (0.3 s), the pull under way
    EXPECT_EQ(world.receiver()->phase(), HumanReceiver::Phase::Pulling);
    EXPECT_GT(world.truth().robots[0].gripForce, 3.0);  // the robot still holds
    return std::pair{sharing, world.plant().hand(hand).force.y()};
  };
  const double weight = 0.29 * kGravity;
  const auto [sharing, pulling] = supportWhile(0.15);
  EXPECT_NEAR(sharing, 0.6 * weight, 0.02 * weight);
  EXPECT_NEAR(pulling, weight, 0.03 * weight);
  const auto [springSharing, springPulling] = supportWhile(0.0);  // a pure spring
  EXPECT_LT(springSharing, 0.95 * 0.6 * weight);
  EXPECT_LT(springPulling, 0.95 * weight);
}

TEST(SimHumanReceiver, TimingJitterIsSeeded) {
  auto shareTime = [](std::uint64_t seed) {
    ScenarioSpec spec = robotPresents();
    spec.seed = seed;
    spec.receiver.timingJitter = 0.3;
    SimWorld world(spec);
    while (world.receiver()->phase() != HumanReceiver::Phase::Sharing && world.time() < 5.0) {
      world.step(kTick);
    }
    return world.time();
  };
  EXPECT_DOUBLE_EQ(shareTime(11), shareTime(11));
  EXPECT_NE(shareTime(11), shareTime(12));
}

}  // namespace
}  // namespace handover::drivers::sim
