// The worker's tick loop allocates nothing (DESIGN.md): global operator new is replaced by a
// counting one, and a lockstep run of 10000 ticks after warm-up — with parameter snapshots,
// commands, events and telemetry flowing — must not call it.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include "runtime/worker.hpp"
#include "scripted_task.hpp"

namespace {
std::atomic<long> allocationCount{0};
}  // namespace

void* operator new(std::size_t size) {
  allocationCount.fetch_add(1, std::memory_order_relaxed);
  if (void* memory = std::malloc(size == 0 ? 1 : size)) return memory;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void operator delete(void* memory) noexcept {
  std::free(memory);
}
void operator delete[](void* memory) noexcept {
  std::free(memory);
}
void operator delete(void* memory, std::size_t) noexcept {
  std::free(memory);
}
void operator delete[](void* memory, std::size_t) noexcept {
  std::free(memory);
}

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
  const long before = allocationCount.load();
  worker.publishParameters(testing::parametersForVersion(2), 2);
  worker.postCommand(WorkerCommand{WorkerCommand::Kind::Hold});
  worker.postCommand(WorkerCommand{WorkerCommand::Kind::Resume});
  const LoopStatistics statistics = worker.runUntilFinished();
  const long allocations = allocationCount.load() - before;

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
