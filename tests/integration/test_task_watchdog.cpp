// The task's watchdog on the simulated world (issue: "a sensor silent for more than a few
// periods, a device fault or a missed deadline streak puts the task in a safe hold (grip kept,
// arm stopped) and says why"): each fault injected while the robot carries the object after H2R.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "app/runtime/lockstep_loop.hpp"
#include "scenario_runner_support.hpp"

namespace handover::app {
namespace {

// The R2H part of the object A scenario (the robot starts holding the object, so no camera phase),
// driven tick by tick; the fault is injected 0.5 s after the machine entered Wait (the robot
// carries the object alone until the receiver first touches it, ≈ 6 s later), optionally cleared
// `clearAfter` seconds later, and the run lasts `length` seconds after the fault.
struct WatchdogRun {
  double faultTime = -1.0;
  std::vector<RuntimeEvent> events;
  std::vector<TelemetryRecord> records;  // every tick from the fault on
};

using Injection = std::function<void(SimHandoverTask&, TickContext&)>;

WatchdogRun runWithFault(const Injection& inject, double length, const Injection& clear = nullptr,
                         double clearAfter = 1e9) {
  drivers::sim::ScenarioSpec spec = testing::r2hFromHoldingScenario(60.0);
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  SimHandoverTask task(spec, testing::defaultParameters(), curves);
  WatchdogRun run;
  task.setEventSink(
      [](void* context, const RuntimeEvent& event) {
        static_cast<WatchdogRun*>(context)->events.push_back(event);
        return true;
      },
      &run);
  LockstepLoop loop(task, 0.002);
  TickContext& context = loop.context();
  double holdingSince = -1.0;
  bool cleared = false;
  while (!loop.finished()) {
    if (run.faultTime < 0.0 && holdingSince >= 0.0 && task.time() >= holdingSince + 0.5) {
      inject(task, context);
      run.faultTime = task.time();
    }
    if (clear && !cleared && run.faultTime >= 0.0 && task.time() >= run.faultTime + clearAfter) {
      clear(task, context);
      cleared = true;
    }
    if (run.faultTime >= 0.0 && task.time() >= run.faultTime + length) break;
    const TelemetryRecord& record = loop.tick();
    loop.betweenTicks();
    if (holdingSince < 0.0 && task.machine(0) == MachineKind::R2H &&
        record.robots[0].fsmState == static_cast<std::uint8_t>(core::fsm::R2hState::Wait)) {
      holdingSince = record.time;
    }
    if (run.faultTime >= 0.0) run.records.push_back(record);
    loop.nextTick();
  }
  EXPECT_GE(run.faultTime, 0.0) << "the robot never held the object";
  return run;
}

const RuntimeEvent* firstHold(const WatchdogRun& run) {
  for (const RuntimeEvent& e : run.events) {
    if (e.kind == RuntimeEvent::Kind::HoldEntered) return &e;
  }
  return nullptr;
}

const TelemetryRecord& recordAt(const WatchdogRun& run, double time) {
  for (const TelemetryRecord& r : run.records) {
    if (r.time >= time) return r;
  }
  return run.records.back();
}

// Grip kept, arm stopped, object still held from the hold to `end`.
void expectSafeHold(const WatchdogRun& run, double holdTime, double end) {
  const TelemetryRecord& atHold = recordAt(run, holdTime);
  const RobotTelemetry& robot0 = atHold.robots[0];
  ASSERT_TRUE(robot0.trueContact) << "the robot was carrying the object when the fault came";
  int checked = 0;
  for (const TelemetryRecord& r : run.records) {
    if (r.time < holdTime + 0.01 || r.time > end - 0.01) continue;
    ++checked;
    const RobotTelemetry& robot = r.robots[0];
    EXPECT_NE(robot.holdReason, 0) << "t=" << r.time;
    EXPECT_TRUE(robot.faultHold || robot.holdReason != 0) << "t=" << r.time;
    EXPECT_GE(robot.gripReference, robot0.gripReference - 1e-9) << "grip lowered at t=" << r.time;
    EXPECT_LE(robot.gripperWidth, robot0.gripperWidth + 5e-4) << "gripper opened at t=" << r.time;
    EXPECT_TRUE(robot.trueContact) << "object lost at t=" << r.time;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(robot.armPosition[k], robot0.armPosition[k], 2e-3) << "arm moved at t=" << r.time;
    }
    EXPECT_NEAR(r.objectPosition[1], atHold.objectPosition[1], 3e-3) << "t=" << r.time;
  }
  EXPECT_GT(checked, static_cast<int>(0.9 * (end - holdTime - 0.02) / 0.002)) << "ticks checked";
}

TEST(TaskWatchdog, SilentSensorHoldsAndSaysWhy) {
  // The fingertip sensors stop sending (status stale): after the staleness limit (5 ticks).
  const WatchdogRun run = runWithFault(
      [](SimHandoverTask& t, TickContext&) {
        t.world().sensorModel(0).setStatus(drivers::DeviceStatus::Stale);
      },
      3.0);
  const RuntimeEvent* hold = firstHold(run);
  ASSERT_NE(hold, nullptr);
  EXPECT_EQ(hold->reason, HoldReason::SensorSilent);
  EXPECT_GT(hold->time, run.faultTime);
  EXPECT_LT(hold->time, run.faultTime + 0.02);  // 5 ticks of 2 ms, plus the sample period
  expectSafeHold(run, hold->time, run.faultTime + 3.0);
}

TEST(TaskWatchdog, DisconnectedSensorIsAFingertipFaultAndAFaultedGripperADeviceFault) {
  const WatchdogRun sensor = runWithFault(
      [](SimHandoverTask& t, TickContext&) {
        t.world().sensorModel(0).setStatus(drivers::DeviceStatus::Disconnected);
      },
      2.0);
  const RuntimeEvent* hold = firstHold(sensor);
  ASSERT_NE(hold, nullptr);
  EXPECT_EQ(hold->reason, HoldReason::FingertipFault);
  EXPECT_LT(hold->time, sensor.faultTime + 0.006);
  expectSafeHold(sensor, hold->time, sensor.faultTime + 2.0);

  const WatchdogRun gripper = runWithFault(
      [](SimHandoverTask& t, TickContext&) {
        t.world().gripperModel(0).setStatus(drivers::DeviceStatus::Fault, 7);
      },
      2.0);
  hold = firstHold(gripper);
  ASSERT_NE(hold, nullptr);
  EXPECT_EQ(hold->reason, HoldReason::DeviceFault);
  expectSafeHold(gripper, hold->time, gripper.faultTime + 2.0);
}

TEST(TaskWatchdog, DeadlineMissStreakHoldsUntilTheLoopKeepsTimeAgain) {
  // The worker reports a streak of late ticks at its limit; when the loop keeps time again the
  // hold is cleared and the task goes on (the R2H presentation starts afterwards).
  const WatchdogRun run = runWithFault(
      [](SimHandoverTask&, TickContext& c) { c.deadlineMissStreak = c.deadlineMissLimit; }, 5.0,
      [](SimHandoverTask&, TickContext& c) { c.deadlineMissStreak = 0; }, 1.5);
  const RuntimeEvent* hold = firstHold(run);
  ASSERT_NE(hold, nullptr);
  EXPECT_EQ(hold->reason, HoldReason::DeadlineMisses);
  expectSafeHold(run, hold->time, run.faultTime + 1.49);
  bool cleared = false;
  for (const RuntimeEvent& e : run.events) {
    if (e.kind == RuntimeEvent::Kind::HoldCleared) {
      cleared = true;
      EXPECT_EQ(e.reason, HoldReason::DeadlineMisses);
      EXPECT_NEAR(e.time, run.faultTime + 1.5, 0.005);
    }
  }
  EXPECT_TRUE(cleared);
  EXPECT_EQ(run.records.back().robots[0].holdReason, 0);
}

TEST(TaskWatchdog, EmergencyStopKeepsTheGripAndDoesNotResume) {
  const WatchdogRun run = runWithFault(
      [](SimHandoverTask& t, TickContext&) {
        WorkerCommand c;
        c.kind = WorkerCommand::Kind::EmergencyStop;
        t.command(c);
      },
      3.0,
      [](SimHandoverTask& t, TickContext&) {
        WorkerCommand c;
        c.kind = WorkerCommand::Kind::Resume;
        t.command(c);
      },
      1.0);
  const RuntimeEvent* hold = firstHold(run);
  ASSERT_NE(hold, nullptr);
  EXPECT_EQ(hold->reason, HoldReason::EmergencyStop);
  expectSafeHold(run, hold->time, run.faultTime + 3.0);  // Resume does not end an e-stop
}

}  // namespace
}  // namespace handover::app
