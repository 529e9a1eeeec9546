// The worker loop with a scripted task: lockstep tick counting, parameter snapshots (adoption,
// echo, no torn reads under concurrent publishing), commands and events in order, deadline misses
// and the miss streak, the real-time rate, ring overflow, and the realtime-priority report.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

#include "app/runtime/worker.hpp"
#include "scripted_task.hpp"

namespace handover::app {
namespace {

using testing::ScriptedTask;
using Clock = std::chrono::steady_clock;

WorkerOptions lockstepOptions() {
  WorkerOptions options;
  options.mode = LoopMode::Lockstep;
  return options;
}

std::vector<RuntimeEvent> drain(SpscRing<RuntimeEvent>& ring) {
  std::vector<RuntimeEvent> events;
  RuntimeEvent event;
  while (ring.pop(event)) events.push_back(event);
  return events;
}

void waitUntilFinished(const Worker& worker) {
  const auto limit = Clock::now() + std::chrono::seconds(20);
  while (!worker.finished() && Clock::now() < limit)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(worker.finished());
}

TEST(WorkerLockstep, RunsExactlyNTicksWithConsecutiveNumbersAndNominalPeriods) {
  auto task = std::make_unique<ScriptedTask>();
  task->finishAfter = 1000;
  Worker worker(*task, lockstepOptions());
  const LoopStatistics statistics = worker.runUntilFinished();

  EXPECT_EQ(task->ticks, 1000u);
  EXPECT_EQ(statistics.ticks, 1000u);
  EXPECT_TRUE(statistics.lockstep);
  EXPECT_EQ(statistics.overruns, 0u);
  for (std::uint64_t i = 0; i < 1000; ++i) {
    ASSERT_EQ(task->contexts[i].tick, i);
    ASSERT_EQ(task->contexts[i].period, 0.002);
    ASSERT_EQ(task->contexts[i].measuredPeriod, 0.002);
    ASSERT_EQ(task->contexts[i].deadlineMissStreak, 0);
  }
  TelemetryRecord record;
  std::uint64_t expected = 0;
  while (worker.telemetry().pop(record)) {
    ASSERT_EQ(record.tick, expected);
    ASSERT_EQ(record.period, 0.002);
    ASSERT_EQ(record.robots[0].gripForce, static_cast<double>(expected));
    ASSERT_FALSE(record.overrun);
    ++expected;
  }
  EXPECT_EQ(expected, 1000u);
  const auto events = drain(worker.events());
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, RuntimeEvent::Kind::Finished);
  EXPECT_DOUBLE_EQ(events[0].time, 2.0);
}

TEST(WorkerLockstep, ThreadedRunStopsWhenTheTaskFinishes) {
  auto task = std::make_unique<ScriptedTask>();
  task->finishAfter = 500;
  WorkerOptions options = lockstepOptions();
  options.rate = 1000.0;
  Worker worker(*task, options);
  worker.start();
  waitUntilFinished(worker);
  worker.stop();
  EXPECT_EQ(task->ticks, 500u);
  EXPECT_EQ(worker.statistics().ticks, 500u);
  for (std::uint64_t i = 0; i < 500; ++i) {
    ASSERT_EQ(task->contexts[i].tick, i);
    ASSERT_EQ(task->contexts[i].measuredPeriod, 0.001);
  }
}

TEST(WorkerLockstep, MaxTicksAndStopRequestEndTheLoop) {
  auto task = std::make_unique<ScriptedTask>();
  WorkerOptions options = lockstepOptions();
  options.maxTicks = 123;
  Worker worker(*task, options);
  EXPECT_EQ(worker.runUntilFinished().ticks, 123u);
  EXPECT_EQ(task->ticks, 123u);
  EXPECT_TRUE(drain(worker.events()).empty());  // not finished by the task: no Finished event

  auto endless = std::make_unique<ScriptedTask>();
  Worker unbounded(*endless, lockstepOptions());
  unbounded.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  unbounded.stop();
  EXPECT_FALSE(unbounded.running());
  EXPECT_GT(endless->ticks, 0u);
  EXPECT_EQ(unbounded.statistics().ticks, endless->ticks);
}

TEST(WorkerParameters, AdoptedAtATickBoundaryEchoedAndAnnounced) {
  auto task = std::make_unique<ScriptedTask>();
  task->checkParameters = true;
  WorkerOptions options = lockstepOptions();
  options.maxTicks = 10;
  Worker worker(*task, options);
  worker.publishParameters(testing::parametersForVersion(7), 7);
  worker.runUntilFinished();
  EXPECT_EQ(task->adoptCount, 1u);
  EXPECT_EQ(task->firstAdoptTick, 0u);  // before the first tick
  EXPECT_EQ(task->tornSnapshots, 0u);
  for (int i = 0; i < 10; ++i) ASSERT_EQ(task->recordVersions[i], 7u);
  TelemetryRecord record;
  while (worker.telemetry().pop(record)) ASSERT_EQ(record.parameterVersion, 7u);
  auto events = drain(worker.events());
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, RuntimeEvent::Kind::ParametersAdopted);
  EXPECT_EQ(events[0].parameterVersion, 7u);

  // Two publications between runs: only the newest is adopted.
  worker.publishParameters(testing::parametersForVersion(8), 8);
  worker.publishParameters(testing::parametersForVersion(9), 9);
  const LoopStatistics statistics = worker.runUntilFinished();
  EXPECT_EQ(task->adoptCount, 2u);
  EXPECT_EQ(task->lastVersion, 9u);
  EXPECT_EQ(statistics.parameterVersion, 9u);
  EXPECT_EQ(task->recordVersions[10], 9u);
  events = drain(worker.events());
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].parameterVersion, 9u);
}

TEST(WorkerParameters, NeverTornWhilePublishedFromAnotherThread) {
  auto task = std::make_unique<ScriptedTask>();
  task->checkParameters = true;
  WorkerOptions options = lockstepOptions();
  options.telemetryCapacity = 64;  // mostly dropping: only the snapshots matter here
  options.eventCapacity = 64;
  Worker worker(*task, options);
  worker.publishParameters(testing::parametersForVersion(1), 1);  // adopted at tick 0
  worker.start();
  // Publish without pause until the worker has adopted 1000 snapshots while they were being
  // written (on a loaded machine the two threads may share a core and rarely overlap: 1 s).
  std::atomic<std::uint32_t> lastPublished{0};
  std::thread publisher([&worker, &lastPublished, &task] {
    const auto until = Clock::now() + std::chrono::seconds(1);
    std::uint32_t version = 2;
    for (;; ++version) {
      worker.publishParameters(testing::parametersForVersion(version), version);
      if (version % 256 == 0 && version >= 20000 &&
          (task->adoptions.load(std::memory_order_relaxed) >= 1000 || Clock::now() > until))
        break;
    }
    lastPublished.store(version);
  });
  publisher.join();
  const std::uint32_t last = lastPublished.load();
  // Let the worker see the last one.
  const auto limit = Clock::now() + std::chrono::seconds(10);
  while (worker.statistics().parameterVersion != last && Clock::now() < limit)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  worker.stop();

  std::printf("%zu snapshots adopted of %u published in %llu ticks\n", task->adoptCount, last,
              static_cast<unsigned long long>(task->ticks));
  EXPECT_EQ(task->lastVersion, last);
  EXPECT_GT(task->adoptCount, 1u);
  EXPECT_EQ(task->tornSnapshots, 0u);
  EXPECT_EQ(task->versionRegressions, 0u);
  EXPECT_EQ(task->echoMismatches, 0u);
}

TEST(WorkerCommands, ReachTheTaskInOrderAtTickBoundaries) {
  auto task = std::make_unique<ScriptedTask>();
  WorkerOptions options = lockstepOptions();
  options.maxTicks = 3;
  Worker worker(*task, options);
  const WorkerCommand::Kind kinds[] = {
      WorkerCommand::Kind::Start, WorkerCommand::Kind::Hold, WorkerCommand::Kind::Resume,
      WorkerCommand::Kind::EmergencyStop, WorkerCommand::Kind::Stop};
  for (auto kind : kinds) ASSERT_TRUE(worker.postCommand(WorkerCommand{kind}));
  worker.runUntilFinished();
  ASSERT_EQ(task->commandCount, 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(task->commands[i], kinds[i]);
    EXPECT_EQ(task->commandTicks[i], 0u);  // all drained before the first tick
  }
}

TEST(WorkerCommands, PostedWhileRunningArriveInOrder) {
  auto task = std::make_unique<ScriptedTask>();
  WorkerOptions options = lockstepOptions();
  options.commandCapacity = 16;
  options.telemetryCapacity = 64;
  Worker worker(*task, options);
  worker.start();
  constexpr std::size_t kCount = 1000;
  for (std::size_t i = 0; i < kCount; ++i) {
    const WorkerCommand command{static_cast<WorkerCommand::Kind>(i % 5)};
    while (!worker.postCommand(command)) std::this_thread::yield();
  }
  const auto limit = Clock::now() + std::chrono::seconds(10);
  while (worker.commandsPending() > 0 && Clock::now() < limit)  // a popped one is forwarded
    std::this_thread::sleep_for(std::chrono::milliseconds(1));  // before the loop can end
  worker.stop();
  ASSERT_EQ(task->commandCount, kCount);
  for (std::size_t i = 0; i < kCount; ++i) {
    ASSERT_EQ(task->commands[i], static_cast<WorkerCommand::Kind>(i % 5)) << i;
    if (i > 0) {
      ASSERT_GE(task->commandTicks[i], task->commandTicks[i - 1]);
    }
  }
}

TEST(WorkerEvents, FromTheTaskComeOutOfTheRingInOrder) {
  auto task = std::make_unique<ScriptedTask>();
  task->finishAfter = 100;
  task->emitEachTick = true;
  WorkerOptions options = lockstepOptions();
  options.consumers = 2;
  Worker worker(*task, options);
  worker.runUntilFinished();
  for (int consumer = 0; consumer < 2; ++consumer) {
    const auto events = drain(worker.events(consumer));
    ASSERT_EQ(events.size(), 101u);
    for (int i = 0; i < 100; ++i) {
      ASSERT_EQ(events[i].kind, RuntimeEvent::Kind::Transition);
      ASSERT_EQ(events[i].time, static_cast<double>(i));
      ASSERT_EQ(events[i].robot, i % 2);
    }
    EXPECT_EQ(events[100].kind, RuntimeEvent::Kind::Finished);
    EXPECT_EQ(worker.telemetry(consumer).size(), 100u);
  }
}

TEST(WorkerDeadlines, ALongTickIsAnOverrunAndTheTaskSeesTheStreak) {
  auto task = std::make_unique<ScriptedTask>();
  task->spinFrom = 10;
  task->spinTo = 11;
  task->spinSeconds = 5 * 0.002;  // five periods
  WorkerOptions options;          // real time, 500 Hz
  options.maxTicks = 30;
  Worker worker(*task, options);
  const LoopStatistics statistics = worker.runUntilFinished();
  EXPECT_GE(statistics.overruns, 1u);
  EXPECT_GE(statistics.skippedPeriods, 1u);
  EXPECT_GE(statistics.longestMissStreak, 1);
  EXPECT_GE(task->maxStreak, 1);
  EXPECT_GE(task->contexts[11].deadlineMissStreak, 1);  // the tick after the long one
  EXPECT_GE(task->contexts[11].measuredPeriod, 0.008);
  EXPECT_GE(statistics.longestTick, 0.01);
  EXPECT_EQ(statistics.ticks, 30u);
}

TEST(WorkerDeadlines, ConsecutiveLongTicksBuildAStreakAndTripTheWatchdog) {
  auto task = std::make_unique<ScriptedTask>();
  task->spinFrom = 5;
  task->spinTo = 13;
  task->spinSeconds = 2.5 * 0.002;  // every tick misses the next release by more than a period
  WorkerOptions options;
  options.maxTicks = 20;
  options.deadlineMissLimit = 5;
  options.stallPeriods = 2.0;
  Worker worker(*task, options);
  const LoopStatistics statistics = worker.runUntilFinished();
  EXPECT_GE(task->maxStreak, 5);
  EXPECT_GE(statistics.longestMissStreak, 5);
  EXPECT_GE(statistics.missStreakTrips, 1u);
  EXPECT_GE(statistics.overruns, 5u);
  EXPECT_GE(statistics.stalls, 8u);
}

TEST(WorkerRealTime, RunsAtTheRequestedRateOnAverage) {
  auto task = std::make_unique<ScriptedTask>();
  task->finishAfter = 200;
  Worker worker(*task);  // 500 Hz, real time
  const auto begin = Clock::now();
  worker.start();
  waitUntilFinished(worker);
  worker.stop();
  const double elapsed = std::chrono::duration<double>(Clock::now() - begin).count();
  EXPECT_GT(elapsed, 0.35);
  EXPECT_LT(elapsed, 2.0);
  const LoopStatistics statistics = worker.statistics();
  EXPECT_EQ(statistics.ticks, 200u);
  EXPECT_EQ(statistics.period.count, 199u);
  EXPECT_GT(statistics.period.mean, 0.0015);
  EXPECT_LT(statistics.period.mean, 0.01);
  EXPECT_LE(statistics.period.min, statistics.period.p99);
  EXPECT_LE(statistics.period.p99, statistics.period.max);
  EXPECT_LE(statistics.execution.p99, statistics.execution.max);
  EXPECT_GT(task->contexts[100].measuredPeriod, 0.0);
  EXPECT_EQ(task->contexts[100].period, 0.002);
}

TEST(WorkerRings, OverflowCountsDropsInsteadOfBlocking) {
  auto task = std::make_unique<ScriptedTask>();
  task->finishAfter = 100;
  task->emitEachTick = true;
  WorkerOptions options = lockstepOptions();
  options.telemetryCapacity = 16;
  options.eventCapacity = 8;
  options.commandCapacity = 4;
  Worker worker(*task, options);
  int accepted = 0;
  for (int i = 0; i < 10; ++i) accepted += worker.postCommand(WorkerCommand{}) ? 1 : 0;
  EXPECT_EQ(accepted, 4);
  EXPECT_EQ(worker.commandsDropped(), 6u);
  const LoopStatistics statistics = worker.runUntilFinished();
  EXPECT_EQ(task->ticks, 100u);
  EXPECT_EQ(worker.telemetry().size(), 16u);
  EXPECT_EQ(worker.telemetry().dropped(), 84u);
  EXPECT_EQ(statistics.telemetryDropped, 84u);
  EXPECT_EQ(statistics.eventsDropped, 101u - 8u);  // 100 transitions and Finished
  TelemetryRecord record;
  ASSERT_TRUE(worker.telemetry().pop(record));
  EXPECT_EQ(record.tick, 0u);  // the oldest kept, the newest dropped
}

TEST(WorkerLockstep, PacedRunNeverRunsTheTaskClockFasterThanSpeedTimesTheWallClock) {
  auto task = std::make_unique<ScriptedTask>();
  task->finishAfter = 251;  // 0.5 s of task time after the first tick at 500 Hz
  WorkerOptions options = lockstepOptions();
  options.lockstepSpeed = 5.0;
  Worker worker(*task, options);
  EXPECT_EQ(worker.lockstepSpeed(), 5.0);
  const auto begin = Clock::now();
  worker.runUntilFinished();
  const double elapsed = std::chrono::duration<double>(Clock::now() - begin).count();
  EXPECT_EQ(task->ticks, 251u);
  // Tick k is not started before k·period/speed: 250 · 2 ms / 5 = 100 ms at the least (a busy
  // machine only makes it longer). The task still sees the nominal period.
  EXPECT_GE(elapsed, 0.0999);
  EXPECT_EQ(task->contexts[250].measuredPeriod, 0.002);
  worker.setLockstepSpeed(-3.0);  // nonsense is "unpaced"
  EXPECT_EQ(worker.lockstepSpeed(), 0.0);
}

TEST(WorkerLockstep, BackpressureLosesNoRecordOrEventForASlowReader) {
  auto task = std::make_unique<ScriptedTask>();
  task->finishAfter = 3000;
  task->emitEachTick = true;
  WorkerOptions options = lockstepOptions();
  options.telemetryCapacity = 8;
  options.eventCapacity = 32;
  options.lockstepBackpressure = true;
  Worker worker(*task, options);
  worker.start();
  std::vector<std::uint64_t> ticks;
  std::vector<double> eventTimes;
  const auto limit = Clock::now() + std::chrono::seconds(120);  // a safety net only
  while (Clock::now() < limit) {
    TelemetryRecord record;
    while (worker.telemetry().pop(record)) {
      ticks.push_back(record.tick);
      if (ticks.size() % 100 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    RuntimeEvent event;
    while (worker.events().pop(event)) {
      if (event.kind == RuntimeEvent::Kind::Transition) eventTimes.push_back(event.time);
    }
    if (worker.finished() && worker.telemetry().size() == 0 && worker.events().size() == 0) break;
  }
  worker.stop();
  ASSERT_EQ(ticks.size(), 3000u);
  for (std::uint64_t i = 0; i < ticks.size(); ++i) ASSERT_EQ(ticks[i], i);
  ASSERT_EQ(eventTimes.size(), 3000u);
  for (std::size_t i = 0; i < eventTimes.size(); ++i)
    ASSERT_EQ(eventTimes[i], static_cast<double>(i));
  EXPECT_EQ(worker.statistics().telemetryDropped, 0u);
  EXPECT_EQ(worker.statistics().eventsDropped, 0u);
}

TEST(WorkerLockstep, StopEndsALoopThatWaitsForItsReader) {
  auto task = std::make_unique<ScriptedTask>();
  WorkerOptions options = lockstepOptions();
  options.telemetryCapacity = 8;
  options.lockstepBackpressure = true;
  Worker worker(*task, options);
  worker.start();
  const auto limit = Clock::now() + std::chrono::seconds(60);
  while (worker.telemetry().size() < 8 && Clock::now() < limit)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(worker.telemetry().size(), 8u);
  worker.stop();  // returns: the waiting loop sees the request
  EXPECT_FALSE(worker.running());
  EXPECT_EQ(task->ticks, 8u);  // nothing ran without room for its record
  EXPECT_EQ(worker.telemetry().dropped(), 0u);
}

TEST(WorkerOptionsCheck, RejectsRatesAndCountsOutOfRange) {
  ScriptedTask* task = new ScriptedTask;
  std::unique_ptr<ScriptedTask> owner(task);
  WorkerOptions options;
  options.rate = 2500.0;
  EXPECT_THROW(Worker(*task, options), std::invalid_argument);
  options.rate = 0.0;
  EXPECT_THROW(Worker(*task, options), std::invalid_argument);
  options = WorkerOptions{};
  options.consumers = 5;
  EXPECT_THROW(Worker(*task, options), std::invalid_argument);
  options = WorkerOptions{};
  options.rate = 2000.0;
  EXPECT_NO_THROW(Worker(*task, options));
}

TEST(WorkerRealtimePriority, ReportsWhatWasAndWasNotGranted) {
  auto task = std::make_unique<ScriptedTask>();
  task->finishAfter = 20;
  WorkerOptions options;
  options.realtimePriority = true;
  options.fifoPriority = 1;
  options.lockMemory = false;  // never lock a test process's memory
  Worker worker(*task, options);
  worker.start();
  const RealtimeReport report = worker.realtimeReport();
  waitUntilFinished(worker);
  worker.stop();
  std::printf("realtime report: %s\n", report.message.c_str());
  EXPECT_TRUE(report.requested);
  EXPECT_FALSE(report.memoryLocked);
  if (report.fifoGranted) {
    EXPECT_NE(report.message.find("SCHED_FIFO granted"), std::string::npos) << report.message;
  } else {
    EXPECT_NE(report.message.find("running as a normal thread"), std::string::npos)
        << report.message;
  }
  EXPECT_NE(report.message.find("memory locking not requested"), std::string::npos);
  EXPECT_EQ(task->ticks, 20u);

  auto plain = std::make_unique<ScriptedTask>();
  plain->finishAfter = 5;
  Worker normal(*plain, lockstepOptions());
  normal.start();
  waitUntilFinished(normal);
  normal.stop();
  EXPECT_FALSE(normal.realtimeReport().requested);
  EXPECT_FALSE(normal.realtimeReport().fifoGranted);
}

TEST(WorkerWatchdog, CurrentTickAgeShowsATickInProgress) {
  auto task = std::make_unique<ScriptedTask>();
  task->spinFrom = 3;
  task->spinTo = 4;
  task->spinSeconds = 0.3;
  task->finishAfter = 5;
  Worker worker(*task, lockstepOptions());
  EXPECT_EQ(worker.currentTickAge(), 0.0);
  worker.start();
  double longest = 0.0;
  while (!worker.finished()) {
    longest = std::max(longest, worker.currentTickAge());
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  worker.stop();
  EXPECT_GT(longest, 0.05);
  EXPECT_EQ(worker.currentTickAge(), 0.0);
  EXPECT_GE(worker.statistics().stalls, 1u);  // 0.3 s ≫ 10 periods
}

}  // namespace
}  // namespace handover::app
