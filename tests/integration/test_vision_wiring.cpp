// The vision stage wired to the task: a vision thread in real-time mode publishes outputs that
// the worker's task reads (triple buffers both ways), an object lost during the servo phase keeps
// the gripper open and the arm stopped until the object is seen again, and outputs that come too
// late (a stalled or slow vision side) are counted and shown, and stop the servo. The R2R
// receiver servos to its first grasp through its camera as the H2R robot does, and without
// camera outputs it does not move (no servo on the world's truth is left).
// The real-time test asserts on what crossed the buffers and in which order, never on how fast:
// it passes on a machine loaded by other processes (scripts/with-cpu-hogs, label realtime).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "app/runtime/worker.hpp"
#include "scenario_runner_support.hpp"

namespace handover::app {
namespace {

// Runs the task to its end in lockstep and returns every tick's record; `betweenTicks(time)` runs
// after each tick, where a lockstep driver would call TickTask::betweenTicks() (the camera step).
template <typename BetweenTicks>
std::vector<TelemetryRecord> runToEnd(SimHandoverTask& task, double period,
                                      BetweenTicks betweenTicks) {
  LockstepLoop loop(task, period);
  std::vector<TelemetryRecord> records;
  while (!loop.finished()) {
    records.push_back(loop.tick());
    betweenTicks(task.time());
    loop.nextTick();
  }
  return records;
}

TEST(VisionWiring, VisionThreadPublishesOutputsTheWorkersTaskReads) {
  drivers::sim::ScenarioSpec spec = testing::shippedScenario("h2r_r2h_object_A.json");
  const core::ControlParameters parameters = testing::defaultParameters();
  SimTaskOptions options;
  options.vision.mode = VisionMode::Thread;
  // What is asserted here is the wiring: which output the task reads and in which order. How
  // fresh the wall clock keeps them depends on the machine's load (a frame under ASan with two
  // busy processes beside it takes longer than the 0.14 s the task accepts), so the staleness
  // limit is a safety net of 10 s here; the limit itself is tested in lockstep below
  // (StaleOutputsAreCountedShownAndStopTheServo), where time does not depend on the machine.
  options.visionStalePeriods = 300.0;
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  SimHandoverTask task(spec, parameters, curves, options);
  ASSERT_NE(task.visionThread(), nullptr);
  ASSERT_TRUE(task.visionThread()->running());

  WorkerOptions worker;
  worker.rate = 250.0;  // real time, as the GUI runs it
  worker.mode = LoopMode::RealTime;
  // Late ticks on a loaded machine must not trip the watchdog (its safe hold is tested in
  // TaskWatchdog): the simulated clock advances by the nominal period per tick whatever the wall
  // clock does, so a slow machine only slows the run down.
  worker.deadlineMissLimit = std::numeric_limits<int>::max();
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
  std::uint32_t lastStaleTicks = 0;
  for (const TelemetryRecord& r : records) {
    const RobotTelemetry& robot = r.robots[0];
    EXPECT_GE(robot.visionFrames, lastFrames) << "the task reads the newest output";
    lastFrames = robot.visionFrames;
    EXPECT_EQ(robot.visionStaleTicks, lastStaleTicks + (robot.visionStale ? 1u : 0u));
    lastStaleTicks = robot.visionStaleTicks;
    if (robot.visionStale) {
      EXPECT_FALSE(robot.visionValid);
    }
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
  EXPECT_EQ(lastStaleTicks, task.visionStaleTicks());
  std::printf("%llu outputs published, %zu records, %d with a valid output, %u stale ticks\n",
              static_cast<unsigned long long>(published), records.size(), valid, lastStaleTicks);
  EXPECT_GT(valid, 0);
  EXPECT_TRUE(moved) << "the arm followed the camera's servo";
  // The servo approached: the arm moved toward the object (start offset −0.15 m along x).
  EXPECT_GT(records.back().robots[0].armPosition[0], records.front().robots[0].armPosition[0]);
}

TEST(VisionWiring, ObjectLostKeepsTheGripperOpenAndTheArmStopped) {
  drivers::sim::ScenarioSpec spec = testing::shippedScenario("h2r_r2h_object_A.json");
  constexpr double kCoverFrom = 1.0, kCoverTo = 2.5;  // s: the camera sees nothing
  // Long enough to see the servo resume (asserted within 0.5 s of uncovering); every camera frame
  // costs, and nothing after that is asserted.
  spec.duration = kCoverTo + 0.8;
  const core::ControlParameters parameters = testing::defaultParameters();
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  SimHandoverTask task(spec, parameters, curves);
  ASSERT_NE(task.vision(), nullptr);
  int transitions = 0;
  task.setEventSink(
      [](void* count, const RuntimeEvent& event) {
        if (event.kind == RuntimeEvent::Kind::Transition) ++*static_cast<int*>(count);
        return true;
      },
      &transitions);
  const std::vector<TelemetryRecord> records =
      runToEnd(task, 1.0 / parameters.loopRate, [&](double time) {
        task.vision()->setCameraCovered(time >= kCoverFrom && time < kCoverTo);
        task.betweenTicks();
      });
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
  // A lost object is not a stale output: the outputs kept coming on time.
  EXPECT_EQ(task.visionStaleTicks(), 0u);
}

// The vision side stalls (in lockstep: no camera step between ticks, as a vision thread starved
// of CPU would): once the newest output is older than the limit (latency + visionStalePeriods
// frame periods), every tick says so (visionStale) and counts it, the servo stops and the
// gripper does not close; when frames come again the servo resumes and the count stays.
TEST(VisionWiring, StaleOutputsAreCountedShownAndStopTheServo) {
  drivers::sim::ScenarioSpec spec = testing::shippedScenario("h2r_r2h_object_A.json");
  constexpr double kStallFrom = 0.8, kStallTo = 1.4;  // s: no vision step
  spec.duration = kStallTo + 0.6;
  const core::ControlParameters parameters = testing::defaultParameters();
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  SimTaskOptions options;  // lockstep, 30 Hz, 40 ms latency, stale after 3 frame periods
  SimHandoverTask task(spec, parameters, curves, options);
  ASSERT_NE(task.vision(), nullptr);
  const double limit =
      options.vision.latency + options.visionStalePeriods / options.vision.frameRate;  // 0.14 s
  TickContext context;  // for its period
  context.period = 1.0 / parameters.loopRate;
  const std::vector<TelemetryRecord> records = runToEnd(task, context.period, [&](double time) {
    if (time < kStallFrom || time >= kStallTo) task.betweenTicks();
  });

  std::uint32_t count = 0;
  double firstStale = NAN, lastStale = NAN, validAgainAt = NAN, widthAtStale = NAN;
  for (const TelemetryRecord& r : records) {
    const RobotTelemetry& robot = r.robots[0];
    count += robot.visionStale ? 1u : 0u;
    ASSERT_EQ(robot.visionStaleTicks, count) << "t=" << r.time;
    if (r.time < kStallFrom + 1e-9) {
      EXPECT_FALSE(robot.visionStale) << "t=" << r.time;  // frames on time: never stale
      continue;
    }
    if (robot.visionStale) {
      if (std::isnan(firstStale)) {
        firstStale = r.time;
        widthAtStale = robot.gripperWidth;
      }
      lastStale = r.time;
      EXPECT_FALSE(robot.visionValid) << "t=" << r.time;
      EXPECT_NE(robot.armMotion, static_cast<std::uint8_t>(core::fsm::ArmMotionKind::Servo));
      EXPECT_EQ(robot.fsmState, static_cast<std::uint8_t>(core::fsm::H2rState::Init));
      EXPECT_GE(robot.gripperWidth, widthAtStale - 1e-6) << "the gripper closed, t=" << r.time;
    } else if (!std::isnan(lastStale) && std::isnan(validAgainAt) && robot.visionValid) {
      validAgainAt = r.time;
    }
    if (r.time >= kStallTo) continue;
    // Stalled: the newest output was published before the stall, so its frame is at least the
    // latency and at most one more frame period older than the stall; stale once it is older
    // than the limit, and from then on every tick.
    if (r.time > kStallFrom - options.vision.latency + limit + context.period + 1e-9) {
      EXPECT_TRUE(robot.visionStale) << "t=" << r.time;
    }
  }
  ASSERT_FALSE(std::isnan(firstStale)) << "a stalled vision side must show as stale outputs";
  const double frame = 1.0 / options.vision.frameRate;
  EXPECT_GT(firstStale, kStallFrom - options.vision.latency - frame - context.period + limit);
  EXPECT_LE(firstStale, kStallFrom - options.vision.latency + limit + 2.0 * context.period);
  EXPECT_GT(count, static_cast<std::uint32_t>((kStallTo - kStallFrom - limit) / context.period));
  EXPECT_EQ(task.visionStaleTicks(), count);
  // Frames again: the next output (one frame period and the latency) ends the condition.
  EXPECT_LT(lastStale, kStallTo + frame + options.vision.latency + 0.01);
  ASSERT_FALSE(std::isnan(validAgainAt)) << "the servo must resume";
  EXPECT_LT(validAgainAt - kStallTo, 0.2);
}

// The R2R receiver (robots[0]) servos to its first grasp through its eye-in-hand camera: it sees
// the box the giver holds from its start offset (12 cm short of the grasp), moves only on the
// camera's outputs, and closes when the vision output says the grasp is reached (t ≥ t_f and
// ‖e‖ < ε_v, the target image of its own grasp (-0.04, 0)); frames are wanted while it servos
// and closes, and no more once it secures the grasp.
TEST(VisionWiring, R2rReceiverServosToItsGraspThroughTheCamera) {
  drivers::sim::ScenarioSpec spec = testing::shippedScenario("r2r_object_C.json");
  spec.duration = 8.5;  // grasp reached at ≈ 5.7 s, the receiver's cue sent at ≈ 7.9 s
  core::ControlParameters parameters = testing::defaultParameters();
  parameters.shareTime = 0.5;  // cue soon after the grasp (20 s by default)
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  SimHandoverTask task(spec, parameters, curves);
  ASSERT_EQ(task.machine(0), MachineKind::R2RReceiver);
  ASSERT_NE(task.vision(), nullptr) << "the R2R receiver carries the camera";
  std::vector<RuntimeEvent> events;
  task.setEventSink(
      [](void* list, const RuntimeEvent& event) {
        static_cast<std::vector<RuntimeEvent>*>(list)->push_back(event);
        return true;
      },
      &events);
  const std::vector<TelemetryRecord> records =
      runToEnd(task, 1.0 / parameters.loopRate, [&](double) { task.betweenTicks(); });

  const auto fixedForce = static_cast<std::uint8_t>(core::GripMode::FixedForce);
  const auto init = static_cast<std::uint8_t>(core::fsm::R2rReceiverState::Init);
  const TelemetryRecord* closing = nullptr;  // first tick of Init/Closing
  double firstOutput = NAN, peakError = 0.0;
  for (const TelemetryRecord& r : records) {
    const RobotTelemetry& receiver = r.robots[0];
    EXPECT_EQ(r.robots[1].visionFrames, 0u) << "the giver has no camera";
    if (receiver.fsmState == init && receiver.servoEnabled && receiver.gripMode == fixedForce) {
      closing = &r;
      break;
    }
    if (receiver.visionFrames > 0 && std::isnan(firstOutput)) firstOutput = r.time;
    // Seen from the start offset on: once the first output is there, never lost.
    if (receiver.visionFrames > 0) {
      EXPECT_TRUE(receiver.visionValid) << "t=" << r.time;
    }
    // The arm servos only on a camera output.
    if (receiver.armMotion == static_cast<std::uint8_t>(core::fsm::ArmMotionKind::Servo)) {
      EXPECT_TRUE(receiver.visionValid) << "t=" << r.time;
    }
    peakError = std::max(peakError, receiver.servoError);
  }
  ASSERT_NE(closing, nullptr) << "the receiver never reached its grasp";
  const RobotTelemetry& atGrasp = closing->robots[0];
  std::printf("R2R receiver: grasp reached at %.3f s, |e| = %.3f mm (peak %.1f mm), %u frames\n",
              closing->time, 1e3 * atGrasp.servoError, 1e3 * peakError, atGrasp.visionFrames);
  EXPECT_LT(firstOutput, 0.1);  // the first frame and its latency
  EXPECT_TRUE(atGrasp.visionValid);
  EXPECT_TRUE(atGrasp.visionGraspReached);
  EXPECT_TRUE(atGrasp.servoTrajectoryEnded);
  EXPECT_LT(atGrasp.servoError, parameters.servoTolerance);  // ε_v
  EXPECT_GT(peakError, 10.0 * parameters.servoTolerance);    // a real approach
  EXPECT_GT(closing->time, parameters.servoTrajectoryTime);  // not before t_f
  EXPECT_GT(atGrasp.visionFrames, 100u);
  // The approach: 12 cm along world x from the start offset.
  EXPECT_NEAR(atGrasp.armPosition[0] - records.front().robots[0].armPosition[0], 0.12, 0.01);
  // It closes, secures and cues: Init → Wait ("cue sent"); no frames after the grasp is secured.
  const auto cue = std::find_if(events.begin(), events.end(), [](const RuntimeEvent& e) {
    return e.kind == RuntimeEvent::Kind::Transition && e.robot == 0 &&
           std::string(e.transition.machine) == "R2R receiver" &&
           std::string(e.transition.to) == "Wait";
  });
  ASSERT_NE(cue, events.end()) << "the receiver never sent its cue";
  EXPECT_EQ(std::string(cue->transition.guard), "cue sent");
  const std::uint32_t framesAtEnd = records.back().robots[0].visionFrames;
  for (const TelemetryRecord& r : records) {
    if (r.time >= cue->time) {
      EXPECT_EQ(r.robots[0].visionFrames, framesAtEnd) << "t=" << r.time;
    }
  }
  EXPECT_EQ(task.visionStaleTicks(), 0u);  // lockstep: every output on time
}

// Without camera outputs the R2R receiver does not move: there is no servo on the world's truth.
// A vision side that never runs (lockstep without camera steps) makes every output stale once the
// limit has passed; each tick says so and counts it, the arm stays at its start pose, the gripper
// stays open and the receiver waits in Init.
TEST(VisionWiring, R2rReceiverWithoutCameraOutputsStaysAndCountsStaleTicks) {
  drivers::sim::ScenarioSpec spec = testing::shippedScenario("r2r_object_C.json");
  spec.duration = 1.5;
  const core::ControlParameters parameters = testing::defaultParameters();
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  SimTaskOptions options;
  SimHandoverTask task(spec, parameters, curves, options);
  ASSERT_NE(task.vision(), nullptr);
  const double limit =
      options.vision.latency + options.visionStalePeriods / options.vision.frameRate;
  LockstepLoop loop(task, 1.0 / parameters.loopRate);
  const TickContext& context = loop.context();
  std::uint32_t count = 0;
  double startX = NAN, startZ = NAN;
  while (!loop.finished()) {
    const TelemetryRecord& record = loop.tick();  // no betweenTicks(): the camera never delivers
    loop.nextTick();                              // a frame
    const RobotTelemetry& receiver = record.robots[0];
    if (std::isnan(startX)) {
      startX = receiver.armPosition[0];
      startZ = receiver.armPosition[2];
    }
    count += receiver.visionStale ? 1u : 0u;
    ASSERT_EQ(receiver.visionStaleTicks, count) << "t=" << record.time;
    EXPECT_EQ(receiver.visionFrames, 0u);
    EXPECT_FALSE(receiver.visionValid);
    EXPECT_NE(receiver.armMotion, static_cast<std::uint8_t>(core::fsm::ArmMotionKind::Servo));
    EXPECT_EQ(receiver.fsmState, static_cast<std::uint8_t>(core::fsm::R2rReceiverState::Init));
    EXPECT_NEAR(receiver.gripReference, 0.0, 1e-12) << "t=" << record.time;
    EXPECT_NEAR(receiver.armPosition[0], startX, 1e-9) << "t=" << record.time;
    EXPECT_NEAR(receiver.armPosition[2], startZ, 1e-9) << "t=" << record.time;
    if (record.time > limit + context.period) {
      EXPECT_TRUE(receiver.visionStale) << "t=" << record.time;
    }
    EXPECT_FALSE(record.robots[1].visionStale) << "the giver needs no camera";
  }
  EXPECT_EQ(task.visionStaleTicks(), count);
  EXPECT_GT(count, static_cast<std::uint32_t>((spec.duration - limit) / context.period) - 5u);
}

}  // namespace
}  // namespace handover::app
