// The simulated devices behind the ports: the gripper's force loop (≈ 0.15 s response, commands
// at 50 Hz, limits), the arm (limits, lag, relative motions), and the fingertip sensors
// (rate, noise, bias, quantisation, spikes, dropouts, delay) against the scenario's numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "drivers/sim/sim_world.hpp"

namespace handover::drivers::sim {
namespace {

constexpr double kTick = 0.002;

ScenarioSpec heldObject(double grip) {
  ScenarioSpec s;
  s.task = TaskKind::R2H;
  RobotSpec robot;
  robot.startsHolding = true;
  robot.initialGrip = grip;
  robot.graspPoint = Vector2(0.0, 0.03);
  s.robots.push_back(robot);
  return s;
}

void run(SimWorld& world, double seconds) {
  for (int i = 0; i < static_cast<int>(std::lround(seconds / kTick)); ++i) world.step(kTick);
}

TEST(SimGripper, ForceLoopRespondsInAboutPointOneFiveSeconds) {
  SimWorld world(heldObject(2.0));
  run(world, 1.0);
  ASSERT_NEAR(world.truth().robots[0].gripForce, 2.0, 0.05);
  GripperCommand step;
  step.kind = GripperCommand::Kind::Force;
  step.forceReference = 8.0;
  world.gripper(0).command(step);
  const double start = world.time();
  double reached90 = -1.0;
  double peak = 0.0;
  while (world.time() < start + 1.0) {
    world.step(kTick);
    const double f = world.truth().robots[0].gripForce;
    peak = std::max(peak, f);
    if (reached90 < 0.0 && f >= 2.0 + 0.9 * 6.0) reached90 = world.time() - start;
  }
  EXPECT_GT(reached90, 0.08);
  EXPECT_LT(reached90, 0.22);
  EXPECT_LT(peak, 8.0 * 1.15);  // overshoot below 15%
  EXPECT_NEAR(world.truth().robots[0].gripForce, 8.0, 0.1);
  EXPECT_NEAR(world.gripper(0).state().measuredForce, 8.0, 0.1);
}

TEST(SimGripper, CommandsReachTheFingersAtFiftyHertz) {
  GripperModel gripper(GripperModelParameters{}, 0.05);
  GripperCommand move;
  move.kind = GripperCommand::Kind::Velocity;
  move.fingerVelocity = 0.02;
  gripper.command(move);
  gripper.step(0.001, 0.001, 0.0);  // latched at the first step
  move.fingerVelocity = -0.02;
  gripper.command(move);
  double t = 0.001;
  for (int i = 0; i < 15; ++i) gripper.step(t += 0.001, 0.001, 0.0);  // 16 ms: not yet latched
  EXPECT_GT(gripper.state().speed, 0.0);
  for (int i = 0; i < 30; ++i) gripper.step(t += 0.001, 0.001, 0.0);
  EXPECT_LT(gripper.state().speed, 0.0);
}

TEST(SimGripper, LimitsAndFaults) {
  GripperModelParameters p;
  p.maxForce = 10.0;
  GripperModel gripper(p, 0.02);
  GripperCommand open;
  open.kind = GripperCommand::Kind::Open;
  gripper.command(open);
  double t = 0.0;
  for (int i = 0; i < 2000; ++i) gripper.step(t += 0.001, 0.001, 0.0);
  EXPECT_DOUBLE_EQ(gripper.width(), p.maxWidth);
  EXPECT_LE(std::abs(gripper.state().speed), p.maxSpeed);
  // At the force limit the motor no longer closes.
  GripperCommand squeeze;
  squeeze.kind = GripperCommand::Kind::Force;
  squeeze.forceReference = 50.0;
  gripper.command(squeeze);
  for (int i = 0; i < 100; ++i) gripper.step(t += 0.001, 0.001, 10.0);
  EXPECT_GE(gripper.state().speed, 0.0);
  gripper.setStatus(DeviceStatus::Fault, 7);
  EXPECT_EQ(gripper.state().status, DeviceStatus::Fault);
  EXPECT_EQ(gripper.state().faultCode, 7u);
}

TEST(SimArm, FollowsATwistWithinItsLimitsAndLag) {
  ArmModelParameters p;
  ArmModel arm(p, PlanarPose{});
  ArmCommand fast;
  fast.kind = ArmCommand::Kind::Twist;
  fast.twist << 2.0, 0.0, 0.0, 0.0, 0.0, 0.0;  // beyond the speed limit
  arm.command(fast);
  double t = 0.0;
  double previous = 0.0;
  double maxAcceleration = 0.0;
  for (int i = 0; i < 1000; ++i) {
    arm.step(t += 0.001, 0.001);
    const double speed = arm.twist().linear.norm();
    maxAcceleration = std::max(maxAcceleration, (speed - previous) / 0.001);
    previous = speed;
  }
  EXPECT_NEAR(arm.twist().linear.x(), p.maxLinearSpeed, 1e-6);
  EXPECT_LE(maxAcceleration, p.maxLinearAcceleration + 1e-6);
  EXPECT_NEAR(arm.state().pose.translation().x(), arm.pose().position.x(), 1e-12);
}

TEST(SimArm, RelativeMotionGoesOutAndComesBack) {
  ArmModel arm(ArmModelParameters{}, PlanarPose{});
  ArmCommand cue;
  cue.kind = ArmCommand::Kind::RelativeMotion;
  cue.displacement = Eigen::Vector3d(-0.01, 0.0, 0.0);
  cue.duration = 0.2;
  cue.returnToStart = true;
  cue.motionId = 3;
  double t = 0.0;
  double farthest = 0.0;
  for (int i = 0; i < 800; ++i) {
    arm.command(cue);  // repeated every tick: starts once
    arm.step(t += 0.001, 0.001);
    farthest = std::min(farthest, arm.pose().position.x());
  }
  EXPECT_NEAR(farthest, -0.01, 0.0015);
  EXPECT_NEAR(arm.pose().position.x(), 0.0, 5e-4);
  EXPECT_EQ(arm.state().completedMotionId, 3u);
}

TEST(SimSensors, RateNoiseAndDelayMatchTheScenario) {
  ScenarioSpec spec = heldObject(5.0);
  spec.robots[0].sensor.forceNoise = 0.2;
  spec.robots[0].sensor.torqueNoise = 2e-4;
  spec.robots[0].sensor.forceResolution = 0.0;
  SimWorld world(spec);
  run(world, 0.5);
  std::vector<double> errors;
  std::uint32_t sequence = world.sensors(0).latest().sequence;
  const std::uint32_t first = sequence;
  const double start = world.time();
  while (world.time() < start + 10.0) {
    world.step(kTick);
    const FingertipSample s = world.sensors(0).latest();
    if (s.sequence == sequence) continue;
    sequence = s.sequence;
    // Static grasp: the truth does not change, so the error is the noise.
    errors.push_back(s.fingers[1].force.z() - world.truth().robots[0].normalForce[1]);
    EXPECT_NEAR(s.stamp, world.time() - 0.002, 1e-9);
  }
  EXPECT_NEAR(static_cast<double>(sequence - first) / 10.0, 500.0, 0.5);  // samples per second
  const double mean = std::accumulate(errors.begin(), errors.end(), 0.0) / errors.size();
  double variance = 0.0;
  for (const double e : errors) variance += (e - mean) * (e - mean);
  const double deviation = std::sqrt(variance / (errors.size() - 1));
  EXPECT_NEAR(deviation, 0.2, 0.2 * 0.05);
  EXPECT_NEAR(mean, 0.0, 0.02);
}

TEST(SimSensors, BiasQuantisationSpikesAndDropouts) {
  FingertipSensorParameters p;
  p.forceNoise = 0.0;
  p.torqueNoise = 0.0;
  p.forceBias = 0.3;
  p.forceResolution = 0.05;
  p.spikeProbability = 0.02;
  p.spikeMagnitude = 3.0;
  p.dropoutProbability = 0.1;
  p.delay = 0.0;
  FingertipSensorModel sensor(p, 0.001, 5, 1);
  std::array<core::Wrench, 2> truth{};
  truth[0].force = Eigen::Vector3d(0.5, 1.0, 2.0);
  int spikes = 0;
  std::uint32_t sequence = 0;
  for (int i = 1; i <= 20000; ++i) {
    sensor.record(i * 0.001, truth);
    const FingertipSample s = sensor.latest();
    if (s.sequence == sequence) continue;
    sequence = s.sequence;
    const double z = s.fingers[0].force.z();
    EXPECT_NEAR(z / 0.05, std::round(z / 0.05), 1e-9);  // quantised
    const double expected = std::round((2.0 + sensor.bias()[0].force.z()) / 0.05) * 0.05;
    if (std::abs(z - expected) > 1.0) ++spikes;
  }
  const double offered = sensor.samplesTaken() + sensor.samplesDropped();
  EXPECT_NEAR(offered, 10000.0, 1.0);  // 500 Hz over 20 s
  EXPECT_NEAR(sensor.samplesDropped() / offered, 0.1, 0.015);
  EXPECT_GT(spikes, 0);
  EXPECT_LT(spikes, 0.03 * sensor.samplesTaken());
  EXPECT_NE(sensor.bias()[0].force.z(), 0.0);
}

TEST(SimSensors, ADisconnectedSensorSendsNothingNew) {
  SimWorld world(heldObject(5.0));
  run(world, 0.1);
  const std::uint32_t before = world.sensors(0).latest().sequence;
  world.sensorModel(0).setStatus(DeviceStatus::Disconnected);
  run(world, 0.1);
  EXPECT_EQ(world.sensors(0).latest().sequence, before);
  EXPECT_EQ(world.sensors(0).latest().status, DeviceStatus::Disconnected);
}

}  // namespace
}  // namespace handover::drivers::sim
