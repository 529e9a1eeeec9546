// The window's live run (app/session/live_run) on the simulated world, driven as the GUI drives
// it: lockstep speeds, the owner draining its ring, operator commands, and finish() — which holds
// the object safely before stopping and leaves a complete recording with every tick in it.
#include <gtest/gtest.h>

#include <QDir>
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>
#include <chrono>
#include <thread>
#include <vector>

#include "app/headless/headless_runner.hpp"
#include "app/headless/recording_observer.hpp"
#include "app/recording/recording_reader.hpp"
#include "app/session/live_run.hpp"
#include "scenario_runner_support.hpp"

namespace handover::app {
namespace {

using Clock = std::chrono::steady_clock;

std::shared_ptr<const core::LimitSurfaceCurves> curves() {
  static const auto shared = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  return shared;
}

// Drains the owner's ring until `done` holds for the records so far (or the safety net).
template <typename Done>
void drainUntil(LiveRun& run, std::vector<TelemetryRecord>& records, Done done) {
  const auto limit = Clock::now() + std::chrono::seconds(300);
  while (Clock::now() < limit) {
    TelemetryRecord record;
    while (run.telemetry().pop(record)) records.push_back(record);
    RuntimeEvent event;
    while (run.events().pop(event)) {
    }
    if (done(records)) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

TEST(LiveRun, UnpacedRunToItsEndRecordsEveryTickTheOwnerSaw) {
  QTemporaryDir folder;
  ASSERT_TRUE(folder.isValid());
  LiveRunOptions options;
  options.speed = RunSpeed::AsFastAsPossible;
  options.recordPath = QDir(folder.path()).filePath(QStringLiteral("run.csv"));
  options.scenarioFile = QStringLiteral("r2h (test)");
  options.telemetryCapacity = 64;  // small: the lockstep worker waits for the owner
  LiveRun run(testing::r2hFromHoldingScenario(3.0), testing::defaultParameters(), curves(),
              options);
  run.start();
  std::vector<TelemetryRecord> records;
  drainUntil(run, records,
             [&](const auto&) { return run.workerFinished() && run.telemetry().size() == 0; });
  ASSERT_TRUE(run.workerFinished());
  EXPECT_FALSE(run.finish(true).has_value());
  ASSERT_EQ(records.size(), run.statistics().ticks);  // every tick, none lost
  EXPECT_GE(records.back().time, 3.0 - 0.002 - 1e-9);
  for (std::size_t i = 0; i < records.size(); ++i) ASSERT_EQ(records[i].tick, i);
  EXPECT_EQ(run.statistics().telemetryDropped, 0u);

  const Recording recording = readRecording(options.recordPath);
  EXPECT_TRUE(recording.sidecar.summary.complete);
  EXPECT_TRUE(recording.sidecar.summary.endedNormally);
  EXPECT_EQ(recording.sidecar.summary.droppedRows, 0u);
  ASSERT_EQ(recording.records.size(), records.size());
  EXPECT_EQ(recording.records.back().time, records.back().time);
  EXPECT_EQ(recording.records.back().robots[0].gripForce, records.back().robots[0].gripForce);
}

// The window's lockstep run (the worker's loop in LoopMode::Lockstep, camera between ticks) and
// the headless run of the same scenario and seed run the one tick function and write the same
// recording, row for row and column for column (but the tick's wall-clock execution time).
TEST(LiveRun, ALockstepRunInTheWindowRecordsWhatTheHeadlessRunRecords) {
  drivers::sim::ScenarioSpec spec = testing::shippedScenario("h2r_r2h_object_A.json");
  spec.duration = 9.0;  // servo, grasp and move back: the camera and the controller at work
  const core::ControlParameters parameters = testing::defaultParameters();
  QTemporaryDir folder;
  LiveRunOptions options;
  options.speed = RunSpeed::AsFastAsPossible;
  options.recordPath = QDir(folder.path()).filePath(QStringLiteral("window.csv"));
  options.cameraSnapshots = false;
  {
    LiveRun run(spec, parameters, curves(), options);
    run.start();
    std::vector<TelemetryRecord> records;
    drainUntil(run, records,
               [&](const auto&) { return run.workerFinished() && run.telemetry().size() == 0; });
    ASSERT_TRUE(run.workerFinished());
    EXPECT_FALSE(run.finish(true).has_value());
  }
  const QString headless = QDir(folder.path()).filePath(QStringLiteral("headless.csv"));
  {
    RecordingObserver observer(headless, QStringLiteral("h2r_r2h_object_A.json"));
    runScenarioOnce(spec, parameters, curves(), &observer);
  }
  const Recording window = readRecording(options.recordPath);
  const Recording batch = readRecording(headless);
  ASSERT_GT(batch.records.size(), 4000u);
  ASSERT_EQ(window.records.size(), batch.records.size());
  const std::vector<TelemetryColumn> columns = telemetryColumns(spec.robots.size() > 1 ? 2 : 1);
  int differing = 0;
  for (std::size_t row = 0; row < batch.records.size(); ++row) {
    for (const TelemetryColumn& column : columns) {
      if (column.name == "loop_execution") continue;  // the wall clock
      const int robot = column.robot < 0 ? 0 : column.robot;
      const double a = column.read(window.records[row], robot);
      const double b = column.read(batch.records[row], robot);
      if (a == b || (std::isnan(a) && std::isnan(b))) continue;
      if (differing++ < 3) {
        ADD_FAILURE() << "row " << row << " " << column.name << ": window " << a << ", headless "
                      << b;
      }
    }
  }
  EXPECT_EQ(differing, 0);
}

TEST(LiveRun, FinishMidRunHoldsTheObjectFirstAndCompletesTheRecording) {
  QTemporaryDir folder;
  LiveRunOptions options;
  options.speed = RunSpeed::Quintuple;
  options.recordPath = QDir(folder.path()).filePath(QStringLiteral("cut.csv"));
  LiveRun run(testing::r2hFromHoldingScenario(60.0), testing::defaultParameters(), curves(),
              options);
  run.start();
  std::vector<TelemetryRecord> records;
  // The robot presents the bottle and waits for the receiver (R2H Wait, state 1).
  drainUntil(run, records, [](const auto& r) {
    return !r.empty() && r.back().robots[0].machine == 2 && r.back().robots[0].fsmState == 1;
  });
  ASSERT_FALSE(records.empty());
  EXPECT_FALSE(run.finish(false).has_value());
  TelemetryRecord record;
  while (run.telemetry().pop(record)) records.push_back(record);
  EXPECT_EQ(records.back().robots[0].holdReason, static_cast<std::uint8_t>(HoldReason::Operator))
      << "the last tick is the safe hold";
  // From the hold's first tick on, the grip reference never drops and the gripper stays shut.
  const auto held = std::find_if(records.begin(), records.end(), [](const TelemetryRecord& r) {
    return r.robots[0].holdReason != 0;
  });
  ASSERT_NE(held, records.end());
  for (auto it = held; it != records.end(); ++it) {
    EXPECT_GE(it->robots[0].gripReference, held->robots[0].gripReference - 1e-9);
  }
  EXPECT_FALSE(records.back().dropped);
  EXPECT_TRUE(records.back().robots[0].trueContact);

  const Recording recording = readRecording(options.recordPath);
  EXPECT_TRUE(recording.sidecar.summary.complete);
  EXPECT_FALSE(recording.sidecar.summary.endedNormally);
  EXPECT_EQ(recording.records.size(), records.size());
  EXPECT_EQ(recording.records.back().robots[0].holdReason,
            static_cast<std::uint8_t>(HoldReason::Operator));
  EXPECT_EQ(run.finish(false), std::nullopt);  // idempotent
}

TEST(LiveRun, SpeedChangesAmongLockstepSpeedsOnlyAndParametersAreEchoed) {
  LiveRunOptions options;
  options.speed = RunSpeed::Double;
  LiveRun run(testing::r2hFromHoldingScenario(60.0), testing::defaultParameters(), curves(),
              options);
  EXPECT_FALSE(run.setSpeed(RunSpeed::RealTime));
  EXPECT_TRUE(run.setSpeed(RunSpeed::AsFastAsPossible));
  EXPECT_EQ(run.speed(), RunSpeed::AsFastAsPossible);
  run.start();
  core::ControlParameters changed = testing::defaultParameters();
  changed.pullThreshold = 0.9;
  EXPECT_EQ(run.publishParameters(changed), 1u);
  std::vector<TelemetryRecord> records;
  drainUntil(run, records,
             [](const auto& r) { return !r.empty() && r.back().parameterVersion == 1; });
  ASSERT_FALSE(records.empty());
  EXPECT_EQ(records.back().parameterVersion, 1u);
  run.finish(false);
  EXPECT_EQ(run.statistics().parameterVersion, 1u);

  LiveRunOptions realTime;
  realTime.speed = RunSpeed::RealTime;
  LiveRun timed(testing::r2hFromHoldingScenario(1.0), testing::defaultParameters(), curves(),
                realTime);
  EXPECT_FALSE(timed.setSpeed(RunSpeed::Quintuple));
}

TEST(LiveRun, OnlyARealTimeRunAsksForRealtimePriority) {
  // A lockstep worker runs flat out; at SCHED_FIFO it would starve the window's thread.
  LiveRunOptions lockstep;
  lockstep.speed = RunSpeed::AsFastAsPossible;
  lockstep.realtimePriority = true;
  LiveRun unpaced(testing::r2hFromHoldingScenario(0.5), testing::defaultParameters(), curves(),
                  lockstep);
  unpaced.start();
  EXPECT_FALSE(unpaced.realtimeReport().requested);
  unpaced.finish(false);

  LiveRunOptions realTime;
  realTime.speed = RunSpeed::RealTime;
  realTime.realtimePriority = true;
  LiveRun timed(testing::r2hFromHoldingScenario(0.5), testing::defaultParameters(), curves(),
                realTime);
  timed.start();
  EXPECT_TRUE(timed.realtimeReport().requested);  // granted or not depends on the privileges
  EXPECT_FALSE(timed.realtimeReport().message.empty());
  timed.finish(false);
}

TEST(LiveRun, ABadRecordPathIsRefusedWithItsName) {
  LiveRunOptions options;
  options.recordPath = QStringLiteral("/nonexistent-folder/run.csv");
  try {
    LiveRun run(testing::r2hFromHoldingScenario(1.0), testing::defaultParameters(), curves(),
                options);
    FAIL() << "expected a RecordingError";
  } catch (const RecordingError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent-folder/run.csv"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace handover::app
