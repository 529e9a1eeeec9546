// The one lockstep tick loop of the headless runner, the tests and the benchmarks: a tick on the
// caller's thread, the task's non-real-time work between two ticks (the simulated camera's frame),
// the next tick's number — as fast as the CPU allows, with the record prepared as the worker does.
#pragma once

#include <cstdint>

#include "app/runtime/tick_task.hpp"

namespace handover::app {

class LockstepLoop {
 public:
  // `period`: s, the nominal loop period (1 / the parameters' loop rate).
  LockstepLoop(TickTask& task, double period) noexcept : task_(task) {
    context_.period = period;
    context_.measuredPeriod = period;
  }

  bool finished() const noexcept { return task_.finished(); }
  // The next tick's context; a test may change it (a deadline-miss streak, a measured period).
  TickContext& context() noexcept { return context_; }
  const TelemetryRecord& record() const noexcept { return record_; }

  // One tick alone: the worker's own tick function (runTaskTick), so that a lockstep run here and
  // in the worker write the same records.
  const TelemetryRecord& tick() noexcept {
    runTaskTick(task_, context_, 0, false, record_);
    return record_;
  }
  // The work a lockstep driver does between two ticks (TickTask::betweenTicks: may allocate).
  void betweenTicks() noexcept { task_.betweenTicks(); }
  void nextTick() noexcept { ++context_.tick; }
  // A tick, the work between ticks and the next tick's number.
  const TelemetryRecord& step() noexcept {
    tick();
    betweenTicks();
    nextTick();
    return record_;
  }

  // Steps until the task has finished or `onRecord(record)` returns false; the ticks run.
  template <typename OnRecord>
  std::uint64_t run(OnRecord&& onRecord) {
    std::uint64_t ticks = 0;
    while (!task_.finished()) {
      tick();
      ++ticks;
      const bool goOn = onRecord(static_cast<const TelemetryRecord&>(record_));
      betweenTicks();
      nextTick();
      if (!goOn) break;
    }
    return ticks;
  }

 private:
  TickTask& task_;
  TickContext context_;
  TelemetryRecord record_;
};

}  // namespace handover::app
