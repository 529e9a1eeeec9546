// Issue 12, docs/method.md §6 checked live on the simulated world: the robot measures its
// fingertips' noise over the run's first 0.2 s; a noise that hides ψ_p (2 N per component) keeps
// the H2R robot from starting the handover, one that hides the R2H band (ν_w − ν_s)·|f_z,i^w| of
// the light box C (0.55 N) makes the R2H robot keep the object — in both the object is never
// dropped and the robot says why; a noise that keeps R2H Init from ever weighing the empty bottle
// is reported too; the shipped noise (0.125 N per component, a 0.2 N mean error) is measured and
// refuses nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "scenario_runner_support.hpp"

namespace handover::app {
namespace {

using core::fsm::H2rState;
using core::fsm::R2hState;

constexpr auto kForceNoise = static_cast<std::uint8_t>(HoldReason::ForceNoise);

void setForceNoise(drivers::sim::ScenarioSpec& spec, double sigma) {
  for (drivers::sim::RobotSpec& robot : spec.robots) robot.sensor.forceNoise = sigma;
}

// The R2H of box C from the robot already holding it (no camera phase).
drivers::sim::ScenarioSpec r2hOfBoxC(double duration) {
  return testing::r2hFromHoldingScenario(duration, "h2r_r2h_object_C.json", 4.0);
}

TEST(ForceNoise, NoiseThatHidesThePullThresholdKeepsH2rFromStarting) {
  drivers::sim::ScenarioSpec spec = testing::shippedScenario("h2r_r2h_object_A.json");
  setForceNoise(spec, 2.0);
  spec.duration = 1.5;
  const core::ControlParameters parameters = testing::defaultParameters();
  const testing::ScenarioRun run = testing::runScenario(spec, parameters);
  const std::string& message = run.forceNoiseMessages.at(0);
  EXPECT_FALSE(run.dropped);
  double heldFrom = -1.0;
  for (const TelemetryRecord& r : run.records) {
    const RobotTelemetry& robot = r.robots[0];
    EXPECT_EQ(robot.fsmState, static_cast<std::uint8_t>(H2rState::Init)) << r.time;
    EXPECT_LT(robot.trueGripForce, 1e-9) << r.time;  // the gripper never closes on the bottle
    if (robot.holdReason == kForceNoise && heldFrom < 0.0) heldFrom = r.time;
    if (heldFrom >= 0.0) {
      EXPECT_EQ(robot.holdReason, kForceNoise) << r.time;  // latched
      EXPECT_EQ(robot.noiseRefusal, static_cast<std::uint8_t>(NoiseRefusal::PullThreshold));
      // σ_g of 2 N per component through the guards' filter: √2·2·0.196 ≈ 0.55 N.
      EXPECT_NEAR(robot.guardNoise, 0.55, 0.1);
      EXPECT_EQ(robot.armMotion, 0u) << r.time;  // the arm stands
    }
  }
  // The window is 0.2 s of fresh samples (noise_window 0.2 s at 500 Hz).
  EXPECT_GT(heldFrom, 0.19);
  EXPECT_LT(heldFrom, 0.25);
  bool holdEvent = false;
  for (const RuntimeEvent& e : run.events) {
    holdEvent = holdEvent ||
                (e.kind == RuntimeEvent::Kind::HoldEntered && e.reason == HoldReason::ForceNoise);
  }
  EXPECT_TRUE(holdEvent);
  EXPECT_NE(message.find("psi_p = 0.600 N"), std::string::npos) << message;
  EXPECT_NE(message.find("does not start"), std::string::npos) << message;

  // With the check off (k_n = 0) the noise is measured and shown, and nothing is refused.
  core::ControlParameters off = parameters;
  off.noiseMargin = 0.0;
  spec.duration = 0.5;
  const testing::ScenarioRun unchecked = testing::runScenario(spec, off);
  EXPECT_TRUE(unchecked.forceNoiseMessages.at(0).empty());
  const RobotTelemetry& last = unchecked.records.back().robots[0];
  EXPECT_EQ(last.holdReason, 0u);
  EXPECT_NEAR(last.guardNoise, 0.55, 0.1);
}

TEST(ForceNoise, NoiseThatHidesTheSharingBandMakesR2hKeepTheObject) {
  drivers::sim::ScenarioSpec spec = r2hOfBoxC(14.0);  // shares at 6 and 10 s, pulls at 11.5 s
  setForceNoise(spec, 0.55);
  const testing::ScenarioRun run = testing::runScenario(spec, testing::defaultParameters());
  const std::string& message = run.forceNoiseMessages.at(0);
  EXPECT_FALSE(run.dropped);
  bool refused = false;
  for (const TelemetryRecord& r : run.records) {
    const RobotTelemetry& robot = r.robots[0];
    // ψ_p = 0.6 N is above 3σ_g ≈ 0.5 N: the robot starts; the box's band (≈ 0.39 N) is not.
    EXPECT_NE(robot.noiseRefusal, static_cast<std::uint8_t>(NoiseRefusal::PullThreshold));
    EXPECT_LT(robot.fsmState, static_cast<std::uint8_t>(R2hState::Sharing)) << r.time;
    EXPECT_GT(robot.trueGripForce, 1.0) << r.time;  // it keeps the box
    if (robot.holdReason == kForceNoise) {
      refused = true;
      EXPECT_EQ(robot.noiseRefusal, static_cast<std::uint8_t>(NoiseRefusal::SharingBand));
      EXPECT_EQ(robot.fsmState, static_cast<std::uint8_t>(R2hState::Wait));
    }
  }
  EXPECT_TRUE(refused);
  EXPECT_EQ(run.records.back().robots[0].holdReason, kForceNoise);
  // The partner did try: took a share of the weight and pulled on the box.
  double support = 0.0, pull = 0.0;
  for (const TelemetryRecord& r : run.records) {
    support = std::max(support, r.receiverHandSupport);
    pull = std::max(pull, r.receiverHandForce);
  }
  EXPECT_GT(support, 0.3 * spec.object.mass * 9.81);
  EXPECT_GT(pull, 1.0);
  EXPECT_NE(message.find("(nu_w - nu_s)*|f_z,i^w|"), std::string::npos) << message;
  EXPECT_NE(message.find("keeps the object"), std::string::npos) << message;
}

// The empty bottle (B, 1 N) with 0.65 N of force noise: σ_g ≈ 0.18 N leaves ψ_p usable, but the
// slip-velocity estimate never stays under ψ_ω for the settle time, so R2H Init never weighs the
// bottle. It keeps it, and the task says why instead of timing out in silence.
TEST(ForceNoise, AnR2hInitThatNeverSettlesIsReported) {
  drivers::sim::ScenarioSpec spec = testing::r2hFromHoldingScenario(8.0, "h2r_r2h_object_B.json");
  setForceNoise(spec, 0.65);
  const testing::ScenarioRun run = testing::runScenario(spec, testing::defaultParameters());
  EXPECT_FALSE(run.dropped);
  for (const TelemetryRecord& r : run.records) {
    EXPECT_EQ(r.robots[0].fsmState, static_cast<std::uint8_t>(R2hState::Init)) << r.time;
    EXPECT_GT(r.robots[0].trueGripForce, 1.0) << r.time;  // it keeps the bottle
  }
  EXPECT_TRUE(run.forceNoiseMessages.at(0).empty()) << run.forceNoiseMessages.at(0);
  const std::string& message = run.unsettledMessages.at(0);
  EXPECT_NE(message.find("never weighed the object and keeps it"), std::string::npos) << message;
  EXPECT_NE(message.find("psi_omega = 0.050"), std::string::npos) << message;
}

TEST(ForceNoise, TheShippedNoiseIsMeasuredAndRefusesNothing) {
  // The same R2H of the lightest object (the smallest band) with the shipped noise (0.125 N per
  // component: the paper's 0.2 N mean error): the partner's pull releases it.
  drivers::sim::ScenarioSpec spec = r2hOfBoxC(14.0);
  const double shippedNoise = spec.robots[0].sensor.forceNoise;
  ASSERT_NEAR(shippedNoise, 0.125, 1e-12);
  const testing::ScenarioRun run = testing::runScenario(spec, testing::defaultParameters());
  EXPECT_TRUE(run.forceNoiseMessages.at(0).empty()) << run.forceNoiseMessages.at(0);
  EXPECT_TRUE(run.unsettledMessages.at(0).empty()) << run.unsettledMessages.at(0);
  EXPECT_FALSE(run.dropped);
  bool waited = false, released = false;
  for (const TelemetryRecord& r : run.records) {
    const RobotTelemetry& robot = r.robots[0];
    EXPECT_NE(robot.holdReason, kForceNoise) << r.time;
    waited = waited || robot.fsmState == static_cast<std::uint8_t>(R2hState::Wait);
    released = released || robot.fsmState >= static_cast<std::uint8_t>(R2hState::Release);
    if (r.time > 0.25) {
      EXPECT_NEAR(robot.guardNoise, shippedNoise * std::sqrt(2.0) * 0.196, 0.01);
    }
  }
  EXPECT_TRUE(waited);  // past the band check
  EXPECT_TRUE(released);
}

}  // namespace
}  // namespace handover::app
