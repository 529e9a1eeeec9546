// The vision stage wired to the task: a vision thread in real-time mode publishes outputs that
// the worker's task reads (triple buffers both ways), and an object lost during the servo phase
// keeps the gripper open and the arm stopped until the object is seen again.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "runtime/worker.hpp"
#include "scenario_runner_support.hpp"

namespace handover::app {
namespace {

TEST(VisionWiring, VisionThreadPublishesOutputsTheWorkersTaskReads) {
  drivers::sim::ScenarioSpec spec = testing::shippedScenario("h2r_r2h_object_A.json");
  const core::ControlParameters parameters = testing::defaultParameters();
  SimTaskOptions options;
  options.vision.mode = VisionMode::Thread;
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  SimHandoverTask task(spec, parameters, curves, options);
  ASSERT_NE(task.visionThread(), nullptr);
  ASSERT_TRUE(task.visionThread()->running());

  WorkerOptions worker;
  worker.rate = 250.0;  // real time, as the GUI runs it
  worker.mode = LoopMode::RealTime;
  worker.deadlineMissLimit = 1000;  // a loaded CI machine must not trip the watchdog here
  std::vector<TelemetryRecord> records;
  {
    Worker loop(task, worker);
    loop.start();
    // Wait for content, not for time: 15 outputs (≈ 0.5 s at 30 Hz), generous timeout.
    ASSERT_TRUE(task.visionThread()->waitForFrames(15, std::chrono::seconds(60)));
    loop.stop();
    TelemetryRecord record;
    while (loop.telemetry(0).pop(record)) records.push_back(record);
  }
  task.visionThread()->stop();
  const std::uint64_t published = task.visionThread()->framesPublished();
  EXPECT_GE(task.vision()->timing().frames, published);

  ASSERT_FALSE(records.empty());
  std::uint32_t lastFrames = 0;
  int valid = 0;
  bool moved = false;
  for (const TelemetryRecord& r : records) {
    const RobotTelemetry& robot = r.robots[0];
    EXPECT_GE(robot.visionFrames, lastFrames) << "the task reads the newest output";
    lastFrames = robot.visionFrames;
    if (robot.visionValid) {
      ++valid;
      EXPECT_TRUE(std::isfinite(robot.servoError));
      EXPECT_LT(robot.servoError, 0.2);
      if (robot.armMotion == static_cast<std::uint8_t>(core::fsm::ArmMotionKind::Servo) &&
          robot.servoError > 0.0) {
        moved = true;
      }
    }
  }
  EXPECT_GT(lastFrames, 0u);
  EXPECT_LE(lastFrames, task.vision()->timing().frames);
  EXPECT_GT(valid, 0);
  EXPECT_TRUE(moved) << "the arm followed the camera's servo";
  // The servo approached: the arm moved toward the object (start offset −0.15 m along x).
  EXPECT_GT(records.back().robots[0].armPosition[0], records.front().robots[0].armPosition[0]);
}

TEST(VisionWiring, ObjectLostKeepsTheGripperOpenAndTheArmStopped) {
  drivers::sim::ScenarioSpec spec = testing::shippedScenario("h2r_r2h_object_A.json");
  spec.duration = 4.5;
  const core::ControlParameters parameters = testing::defaultParameters();
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  SimHandoverTask task(spec, parameters, curves);
  ASSERT_NE(task.vision(), nullptr);
  constexpr double kCoverFrom = 1.0, kCoverTo = 2.5;  // s: the camera sees nothing
  TickContext context;
  context.period = 1.0 / parameters.loopRate;
  TelemetryRecord record;
  std::vector<TelemetryRecord> records;
  int transitions = 0;
  task.setEventSink(
      [](void* count, const RuntimeEvent& event) {
        if (event.kind == RuntimeEvent::Kind::Transition) ++*static_cast<int*>(count);
        return true;
      },
      &transitions);
  while (!task.finished()) {
    task.tick(context, record);
    records.push_back(record);
    task.vision()->setCameraCovered(task.time() >= kCoverFrom && task.time() < kCoverTo);
    task.betweenTicks();
    ++context.tick;
  }
  EXPECT_EQ(transitions, 0);  // never Grasp while the object was lost

  double lostAt = NAN, widthAtLoss = NAN, xAtStop = NAN, zAtStop = NAN;
  double validAgainAt = NAN;
  for (const TelemetryRecord& r : records) {
    const RobotTelemetry& robot = r.robots[0];
    if (r.time < kCoverFrom) {
      EXPECT_TRUE(robot.visionValid || robot.visionFrames == 0) << "t=" << r.time;
      continue;
    }
    if (r.time < kCoverTo) {
      if (std::isnan(lostAt) && !robot.visionValid) {
        lostAt = r.time;
        widthAtLoss = robot.gripperWidth;
      }
      if (std::isnan(lostAt)) continue;
      // From the loss on: no servo, no closing, the state machine waits in Init.
      EXPECT_FALSE(robot.visionValid) << "t=" << r.time;
      EXPECT_NE(robot.armMotion, static_cast<std::uint8_t>(core::fsm::ArmMotionKind::Servo));
      EXPECT_EQ(robot.fsmState, static_cast<std::uint8_t>(core::fsm::H2rState::Init));
      EXPECT_GE(robot.gripperWidth, widthAtLoss - 1e-6) << "the gripper closed, t=" << r.time;
      EXPECT_NEAR(robot.gripReference, 0.0, 1e-12);
      if (r.time > lostAt + 0.3) {  // the arm has decelerated: it stays where it is
        if (std::isnan(xAtStop)) {
          xAtStop = robot.armPosition[0];
          zAtStop = robot.armPosition[2];
        }
        EXPECT_NEAR(robot.armPosition[0], xAtStop, 5e-4) << "t=" << r.time;
        EXPECT_NEAR(robot.armPosition[2], zAtStop, 5e-4) << "t=" << r.time;
      }
    } else if (std::isnan(validAgainAt) && robot.visionValid) {
      validAgainAt = r.time;
    }
  }
  ASSERT_FALSE(std::isnan(lostAt)) << "covering the camera must lose the object";
  EXPECT_LT(lostAt - kCoverFrom, 0.5);  // within a few frames and the latency
  EXPECT_FALSE(std::isnan(xAtStop));
  // Uncovered, the pipeline matches again and the servo resumes.
  ASSERT_FALSE(std::isnan(validAgainAt));
  EXPECT_LT(validAgainAt - kCoverTo, 0.5);
}

}  // namespace
}  // namespace handover::app
