// The realtime worker: runs a TickTask at a fixed rate with absolute deadlines (or back to back in
// lockstep with a simulated world), adopts versioned parameter snapshots and operator commands at
// tick boundaries, publishes telemetry and events into lock-free rings, and keeps loop statistics.
// In lockstep it also runs the task's betweenTicks() (non-realtime work such as a simulated
// camera frame) after each tick; the real-time loop never does.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/runtime/loop_statistics.hpp"
#include "app/runtime/seq_lock.hpp"
#include "app/runtime/spsc_ring.hpp"
#include "app/runtime/telemetry.hpp"
#include "app/runtime/tick_task.hpp"
#include "core/params/control_parameters.hpp"
#include "core/vision/triple_buffer.hpp"

namespace handover::app {

enum class LoopMode : std::uint8_t {
  RealTime,  // sleep to absolute deadlines start + k·period (CLOCK_MONOTONIC)
  Lockstep,  // no sleeping: ticks back to back; the task still sees the nominal period
};

struct WorkerOptions {
  double rate = 500.0;  // Hz, (0, 2000]
  LoopMode mode = LoopMode::RealTime;
  bool realtimePriority = false;  // try SCHED_FIFO and mlockall in start() (off for tests)
  int fifoPriority = 80;          // 1 … 99
  bool lockMemory = true;      // with realtimePriority: also try mlockall(MCL_CURRENT|MCL_FUTURE)
  double lateTolerance = 0.5;  // periods: a tick starting later than this after its release
                               // is an overrun (as is one after skipped releases)
  int deadlineMissLimit = 5;   // a streak this long is a watchdog trip: counted (LoopStatistics)
                               // and passed to the task (TickContext), which holds safely
  double stallPeriods = 10.0;  // a tick longer than this many periods is a stall
  std::uint64_t maxTicks = 0;  // 0: until the task finishes or stop is requested
  int consumers = 1;           // telemetry and event rings, one per reader (1 … 4)
  std::size_t telemetryCapacity = 4096;
  std::size_t eventCapacity = 1024;
  std::size_t commandCapacity = 64;
  int statisticsInterval = 50;  // ticks between published statistics
  // Lockstep only. Speed: 0 runs the ticks back to back; s > 0 paces them so that the task's
  // clock runs s times the wall clock (the GUI's 2× and 5×; setLockstepSpeed changes it live).
  // A loop slower than that just runs as fast as it can (it never bursts to catch up).
  double lockstepSpeed = 0.0;
  // Lockstep only: before a tick, wait while a telemetry or event ring has no room for it, so
  // that a simulated run loses no record for its readers (the GUI, a recorder); the real-time
  // loop never waits and drops instead.
  bool lockstepBackpressure = false;
};

// What start() got from the operating system.
struct RealtimeReport {
  bool requested = false;
  bool fifoGranted = false;
  bool memoryLocked = false;
  std::string message;  // one line per request: what was and was not granted, and why
};

struct ParameterSnapshot {
  core::ControlParameters parameters;
  std::uint32_t version = 0;
};

// Use (GUI): Worker worker(task, options); worker.publishParameters(p, 1); worker.start();
// then from a 30–60 Hz timer: drain telemetry(0)/events(0), read statistics(); on buttons:
// postCommand({Kind::Hold}); on exit: stop(). Headless: options.mode = Lockstep and
// runUntilFinished() on the calling thread (the same loop, no thread). In lockstep the
// statistics' period is the wall time between ticks; the task and the records see the nominal one.
class Worker {
 public:
  static constexpr int kMaxConsumers = 4;
  static constexpr double kMaxRate = 2000.0;

  // Throws std::invalid_argument for a rate, capacity or count out of range. The worker sets the
  // task's event sink; the task must outlive the worker.
  Worker(TickTask& task, const WorkerOptions& options = {});
  ~Worker();  // stops and joins
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  // --- control side (one thread: the GUI or the headless runner) ---------------------------
  // A validated snapshot; the worker adopts the newest at the start of a tick, calls
  // task.adopt(), echoes `version` in every record and emits RuntimeEvent::ParametersAdopted.
  void publishParameters(const core::ControlParameters& parameters, std::uint32_t version) noexcept;
  // Queued and forwarded to task.command() at the next tick boundary, in order. False (and
  // counted) when the queue is full.
  bool postCommand(const WorkerCommand& command) noexcept;

  // A thread running the loop; applies realtimePriority. Throws std::logic_error if running.
  void start();
  // Lockstep pacing (see WorkerOptions::lockstepSpeed); any thread, adopted at the next tick.
  // Negative or non-finite values are taken as 0.
  void setLockstepSpeed(double speed) noexcept;
  double lockstepSpeed() const noexcept { return lockstepSpeed_.load(std::memory_order_relaxed); }
  void requestStop() noexcept;  // the loop ends after the current tick
  void stop();                  // requestStop() and join
  bool running() const noexcept { return running_.load(std::memory_order_acquire); }
  // True once the loop ended on its own (task finished or maxTicks) or after a stop.
  bool finished() const noexcept { return loopEnded_.load(std::memory_order_acquire); }

  // The same loop on the calling thread (headless runner): until the task finishes, maxTicks or
  // requestStop(). No priority change. Returns the final statistics.
  LoopStatistics runUntilFinished();

  // --- consumer side ------------------------------------------------------------------------
  SpscRing<TelemetryRecord>& telemetry(int consumer = 0) { return *telemetry_.at(consumer); }
  SpscRing<RuntimeEvent>& events(int consumer = 0) { return *events_.at(consumer); }
  // The newest published statistics (every statisticsInterval ticks and at the end). Any thread.
  LoopStatistics statistics() const noexcept { return statistics_.load(); }
  // Valid once start() returned.
  const RealtimeReport& realtimeReport() const noexcept { return realtimeReport_; }
  // How long the tick in progress has been running (s), 0 between ticks: a hung tick shows here.
  double currentTickAge() const noexcept;
  std::uint64_t commandsDropped() const noexcept { return commands_.dropped(); }
  std::size_t commandsPending() const noexcept { return commands_.size(); }
  const WorkerOptions& options() const noexcept { return options_; }

 private:
  void loop() noexcept;
  void resetRun() noexcept;
  void runTick(std::int64_t startNs, bool late, double measuredPeriod) noexcept;
  void publishStatistics() noexcept;
  bool pushEvent(const RuntimeEvent& event) noexcept;
  static bool eventSink(void* context, const RuntimeEvent& event);
  void applyRealtime();
  bool ringsHaveRoom() const noexcept;
  void threadMain() noexcept;

  TickTask& task_;
  WorkerOptions options_;
  std::int64_t periodNs_ = 0;
  std::vector<std::unique_ptr<SpscRing<TelemetryRecord>>> telemetry_;
  std::vector<std::unique_ptr<SpscRing<RuntimeEvent>>> events_;
  SpscRing<WorkerCommand> commands_;
  core::TripleBuffer<ParameterSnapshot> parameters_;
  SeqLock<LoopStatistics> statistics_;
  RealtimeReport realtimeReport_;

  // Loop state (the loop's thread only).
  TelemetryRecord record_;
  LoopStatistics current_;
  DurationAccumulator period_;
  DurationAccumulator execution_;
  std::uint32_t parameterVersion_ = 0;
  int streak_ = 0;

  std::thread thread_;
  std::atomic<double> lockstepSpeed_{0.0};
  std::atomic<bool> stopRequested_{false};
  std::atomic<bool> running_{false};
  std::atomic<bool> loopEnded_{false};
  std::atomic<bool> go_{false};
  std::atomic<std::int64_t> tickStartNs_{0};
};

}  // namespace handover::app
