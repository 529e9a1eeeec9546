// The worker's tick loop allocates nothing (DESIGN.md): global operator new is replaced by a
// counting one, and a lockstep run of 10000 ticks after warm-up — with parameter snapshots,
// commands, events and telemetry flowing — must not call it.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include "app/runtime/worker.hpp"
#include "scripted_task.hpp"

namespace handover::app {
namespace {

TEST(RuntimeAllocation, LockstepTickLoopAllocatesNothing) {
  auto task = std::make_unique<testing::ScriptedTask>();
  task->finishAfter = 1000;
  task->emitEachTick = true;
  task->checkParameters = true;
  WorkerOptions options;
  options.mode = LoopMode::Lockstep;
  options.telemetryCapacity = 256;  // fills up: pushing into a full ring must not allocate either
  options.eventCapacity = 256;
  options.statisticsInterval = 10;
  Worker worker(*task, options);
  worker.publishParameters(testing::parametersForVersion(1), 1);
  worker.postCommand(WorkerCommand{WorkerCommand::Kind::Start});
  worker.runUntilFinished();  // warm-up
  ASSERT_EQ(task->ticks, 1000u);

  task->finishAfter = 11000;
  const long before = handover::testing::allocationCount();
  worker.publishParameters(testing::parametersForVersion(2), 2);
  worker.postCommand(WorkerCommand{WorkerCommand::Kind::Hold});
  worker.postCommand(WorkerCommand{WorkerCommand::Kind::Resume});
  const LoopStatistics statistics = worker.runUntilFinished();
  const long allocations = handover::testing::allocationCount() - before;

  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(statistics.ticks, 10000u);
  EXPECT_EQ(task->ticks, 11000u);
  EXPECT_EQ(task->lastVersion, 2u);
  EXPECT_EQ(task->commandCount, 3u);
  EXPECT_EQ(task->tornSnapshots, 0u);
  EXPECT_GT(statistics.telemetryDropped, 0u);
}

}  // namespace
}  // namespace handover::app
