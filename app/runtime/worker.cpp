// The worker loop: absolute-deadline sleeping on CLOCK_MONOTONIC (or none in lockstep), the tick
// boundary (parameters, commands, task tick, telemetry), loop statistics, and the SCHED_FIFO /
// mlockall requests with a message saying what the system granted.
#include "app/runtime/worker.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace handover::app {
namespace {

std::int64_t monotonicNow() noexcept {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

void sleepUntil(std::int64_t deadlineNs) noexcept {
  timespec deadline{};
  deadline.tv_sec = static_cast<time_t>(deadlineNs / 1'000'000'000);
  deadline.tv_nsec = static_cast<long>(deadlineNs % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
}

// Touch the stack the loop will use, so that with mlockall no page fault happens in a tick.
[[gnu::noinline]] void prefaultStack() noexcept {
  constexpr std::size_t kBytes = 64 * 1024;
  unsigned char stack[kBytes];
  volatile unsigned char* touch = stack;
  for (std::size_t i = 0; i < kBytes; i += 4096) touch[i] = 0;
}

std::string errnoName(int error) {
  switch (error) {
    case EPERM:
      return "EPERM";
    case ENOMEM:
      return "ENOMEM";
    case EINVAL:
      return "EINVAL";
    case EAGAIN:
      return "EAGAIN";
    default:
      return std::to_string(error);
  }
}

std::string memlockLimitText() {
  rlimit limit{};
  if (getrlimit(RLIMIT_MEMLOCK, &limit) != 0) return "unknown";
  if (limit.rlim_cur == RLIM_INFINITY) return "unlimited";
  return std::to_string(limit.rlim_cur / 1024) + " KiB";
}

}  // namespace

Worker::Worker(TickTask& task, const WorkerOptions& options)
    : task_(task), options_(options), commands_(options.commandCapacity) {
  if (!(options_.rate > 0.0) || options_.rate > kMaxRate)
    throw std::invalid_argument("worker rate " + std::to_string(options_.rate) +
                                " Hz is outside (0, 2000] Hz");
  if (options_.consumers < 1 || options_.consumers > kMaxConsumers)
    throw std::invalid_argument("worker consumers " + std::to_string(options_.consumers) +
                                " is outside [1, 4]");
  if (options_.telemetryCapacity < 2 || options_.eventCapacity < 2 || options_.commandCapacity < 2)
    throw std::invalid_argument("worker ring capacities must be at least 2");
  if (options_.fifoPriority < 1 || options_.fifoPriority > 99)
    throw std::invalid_argument("worker SCHED_FIFO priority " +
                                std::to_string(options_.fifoPriority) + " is outside [1, 99]");
  if (options_.deadlineMissLimit < 1)
    throw std::invalid_argument("worker deadline-miss limit must be at least 1");
  if (options_.statisticsInterval < 1)
    throw std::invalid_argument("worker statistics interval must be at least 1 tick");
  periodNs_ = std::llround(1e9 / options_.rate);
  setLockstepSpeed(options_.lockstepSpeed);
  for (int i = 0; i < options_.consumers; ++i) {
    telemetry_.push_back(std::make_unique<SpscRing<TelemetryRecord>>(options_.telemetryCapacity));
    events_.push_back(std::make_unique<SpscRing<RuntimeEvent>>(options_.eventCapacity));
  }
  task_.setEventSink(&Worker::eventSink, this);
  resetRun();
  statistics_.store(current_);
}

Worker::~Worker() {
  stop();
  task_.setEventSink(nullptr, nullptr);
}

void Worker::publishParameters(const core::ControlParameters& parameters,
                               std::uint32_t version) noexcept {
  ParameterSnapshot& snapshot = parameters_.writeSlot();
  snapshot.parameters = parameters;
  snapshot.version = version;
  parameters_.publish();
}

bool Worker::postCommand(const WorkerCommand& command) noexcept {
  return commands_.push(command);
}

void Worker::start() {
  if (thread_.joinable()) throw std::logic_error("worker already started");
  stopRequested_.store(false, std::memory_order_relaxed);
  loopEnded_.store(false, std::memory_order_relaxed);
  go_.store(false, std::memory_order_relaxed);
  running_.store(true, std::memory_order_release);
  thread_ = std::thread([this] { threadMain(); });
  try {
    applyRealtime();
  } catch (...) {
    go_.store(true, std::memory_order_release);
    go_.notify_one();
    throw;
  }
  go_.store(true, std::memory_order_release);
  go_.notify_one();
}

void Worker::threadMain() noexcept {
  go_.wait(false, std::memory_order_acquire);
  prefaultStack();
  loop();
  running_.store(false, std::memory_order_release);
}

void Worker::setLockstepSpeed(double speed) noexcept {
  lockstepSpeed_.store(std::isfinite(speed) && speed > 0.0 ? speed : 0.0,
                       std::memory_order_relaxed);
}

bool Worker::ringsHaveRoom() const noexcept {
  // A tick pushes one record and at most a few events per robot.
  constexpr std::size_t kEventsPerTick = 16;
  for (const auto& ring : telemetry_) {
    if (ring->size() + 1 > ring->capacity()) return false;
  }
  for (const auto& ring : events_) {
    if (ring->size() + kEventsPerTick > ring->capacity()) return false;
  }
  return true;
}

void Worker::requestStop() noexcept {
  stopRequested_.store(true, std::memory_order_release);
}

void Worker::stop() {
  requestStop();
  if (thread_.joinable()) thread_.join();
  running_.store(false, std::memory_order_release);
}

LoopStatistics Worker::runUntilFinished() {
  if (thread_.joinable()) throw std::logic_error("worker already runs on its own thread");
  stopRequested_.store(false, std::memory_order_relaxed);
  loopEnded_.store(false, std::memory_order_relaxed);
  running_.store(true, std::memory_order_release);
  loop();
  running_.store(false, std::memory_order_release);
  return statistics_.load();
}

double Worker::currentTickAge() const noexcept {
  const std::int64_t start = tickStartNs_.load(std::memory_order_relaxed);
  if (start == 0) return 0.0;
  return static_cast<double>(std::max<std::int64_t>(0, monotonicNow() - start)) * 1e-9;
}

void Worker::applyRealtime() {
  realtimeReport_ = RealtimeReport{};
  realtimeReport_.requested = options_.realtimePriority;
  if (!options_.realtimePriority) {
    realtimeReport_.message = "realtime priority not requested: running as a normal thread";
    return;
  }
  std::string message;
  sched_param parameter{};
  parameter.sched_priority = options_.fifoPriority;
  const int fifoError = pthread_setschedparam(thread_.native_handle(), SCHED_FIFO, &parameter);
  if (fifoError == 0) {
    realtimeReport_.fifoGranted = true;
    message = "SCHED_FIFO granted (priority " + std::to_string(options_.fifoPriority) + ")";
  } else if (fifoError == EPERM) {
    message =
        "SCHED_FIFO not permitted (EPERM): running as a normal thread; grant CAP_SYS_NICE or an "
        "rtprio limit to enable it";
  } else {
    message = "SCHED_FIFO failed (" + errnoName(fifoError) + ": " + std::strerror(fifoError) +
              "): running as a normal thread";
  }
#if defined(__SANITIZE_ADDRESS__)
  constexpr bool kSanitized = true;
#else
  constexpr bool kSanitized = false;
#endif
  if (!options_.lockMemory) {
    message += "; memory locking not requested";
  } else if (kSanitized) {
    message += "; mlockall skipped: AddressSanitizer build (its shadow memory cannot be locked)";
  } else if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    realtimeReport_.memoryLocked = true;
    message += "; memory locked (mlockall)";
  } else {
    const int lockError = errno;
    if (lockError == EPERM) {
      message +=
          "; mlockall not permitted (EPERM): pages may fault in a tick; grant CAP_IPC_LOCK to "
          "enable it";
    } else if (lockError == ENOMEM) {
      message += "; mlockall refused (ENOMEM): the process is larger than the memlock limit (" +
                 memlockLimitText() + "); raise it (ulimit -l, limits.conf memlock)";
    } else {
      message +=
          "; mlockall failed (" + errnoName(lockError) + ": " + std::strerror(lockError) + ")";
    }
  }
  realtimeReport_.message = message;
}

bool Worker::eventSink(void* context, const RuntimeEvent& event) {
  return static_cast<Worker*>(context)->pushEvent(event);
}

bool Worker::pushEvent(const RuntimeEvent& event) noexcept {
  bool all = true;
  for (auto& ring : events_) all = ring->push(event) && all;
  return all;
}

void Worker::resetRun() noexcept {
  current_ = LoopStatistics{};
  current_.lockstep = options_.mode == LoopMode::Lockstep;
  current_.nominalPeriod = static_cast<double>(periodNs_) * 1e-9;
  current_.parameterVersion = parameterVersion_;
  period_.reset();
  execution_.reset();
  streak_ = 0;
}

void Worker::publishStatistics() noexcept {
  current_.period = period_.summary();
  current_.execution = execution_.summary();
  current_.parameterVersion = parameterVersion_;
  current_.deadlineMissStreak = streak_;
  std::uint64_t telemetryDropped = 0;
  std::uint64_t eventsDropped = 0;
  for (const auto& ring : telemetry_) telemetryDropped += ring->dropped();
  for (const auto& ring : events_) eventsDropped += ring->dropped();
  current_.telemetryDropped = telemetryDropped;
  current_.eventsDropped = eventsDropped;
  statistics_.store(current_);
}

// The one loop of both modes and both entry points. Releases lie on the grid origin + k·period;
// after a tick so long that whole releases passed, the loop skips to the newest passed release
// (one late tick, then back on the grid) rather than running a burst of catch-up ticks.
void Worker::loop() noexcept {
  resetRun();
  const bool lockstep = options_.mode == LoopMode::Lockstep;
  const double nominal = static_cast<double>(periodNs_) * 1e-9;
  const auto toleranceNs =
      static_cast<std::int64_t>(options_.lateTolerance * static_cast<double>(periodNs_));
  const std::int64_t origin = monotonicNow();
  std::uint64_t release = 0;  // grid index of the next tick
  std::int64_t previousStart = 0;
  bool endedByTask = false;
  // Lockstep pacing: tick k of a pace anchored at (paceTick, paceOrigin) is due at
  // paceOrigin + (k − paceTick)·period/speed; re-anchored when the speed changes or the loop
  // fell behind by more than kPaceSlackNs (no catch-up burst).
  constexpr std::int64_t kPaceSlackNs = 100'000'000;
  double paceSpeed = 0.0;
  std::uint64_t paceTick = 0;
  std::int64_t paceOrigin = origin;

  while (!stopRequested_.load(std::memory_order_acquire)) {
    if (task_.finished()) {
      endedByTask = true;
      break;
    }
    if (options_.maxTicks != 0 && current_.ticks >= options_.maxTicks) break;

    bool late = false;
    std::int64_t start = 0;
    if (lockstep) {
      if (options_.lockstepBackpressure && !ringsHaveRoom()) {
        sleepUntil(monotonicNow() + 200'000);  // a reader catches up: no record is lost
        continue;
      }
      const double speed = lockstepSpeed_.load(std::memory_order_relaxed);
      if (speed != paceSpeed) {
        paceSpeed = speed;
        paceTick = current_.ticks;
        paceOrigin = monotonicNow();
      }
      if (paceSpeed > 0.0) {
        const std::int64_t due =
            paceOrigin + static_cast<std::int64_t>(static_cast<double>(current_.ticks - paceTick) *
                                                   static_cast<double>(periodNs_) / paceSpeed);
        const std::int64_t now = monotonicNow();
        if (now - due > kPaceSlackNs) {
          paceTick = current_.ticks;
          paceOrigin = now;
        } else if (due > now) {
          sleepUntil(due);
        }
      }
      start = monotonicNow();
    } else {
      std::int64_t releaseNs = origin + static_cast<std::int64_t>(release) * periodNs_;
      const std::int64_t now = monotonicNow();
      if (now - releaseNs >= periodNs_) {  // whole releases passed: skip to the newest one
        const auto newest = static_cast<std::uint64_t>((now - origin) / periodNs_);
        current_.skippedPeriods += newest - release;
        release = newest;
        releaseNs = origin + static_cast<std::int64_t>(release) * periodNs_;
        late = true;
      }
      sleepUntil(releaseNs);
      start = monotonicNow();
      if (start - releaseNs > toleranceNs) late = true;
    }

    if (current_.ticks > 0) period_.record(start - previousStart);
    const double measured = lockstep || current_.ticks == 0
                                ? nominal
                                : static_cast<double>(start - previousStart) * 1e-9;
    previousStart = start;
    if (late) {
      ++current_.overruns;
      ++streak_;
      current_.longestMissStreak = std::max(current_.longestMissStreak, streak_);
      if (streak_ == options_.deadlineMissLimit) ++current_.missStreakTrips;
    } else {
      streak_ = 0;
    }

    runTick(start, late, measured);
    if (lockstep) task_.betweenTicks();  // outside the tick's execution time
    ++release;
    if (current_.ticks % static_cast<std::uint64_t>(options_.statisticsInterval) == 0)
      publishStatistics();
  }

  if (endedByTask) {
    RuntimeEvent event;
    event.kind = RuntimeEvent::Kind::Finished;
    event.time = task_.time();
    pushEvent(event);
  }
  publishStatistics();
  loopEnded_.store(true, std::memory_order_release);
}

void Worker::runTick(std::int64_t startNs, bool late, double measuredPeriod) noexcept {
  tickStartNs_.store(startNs, std::memory_order_relaxed);
  if (parameters_.update()) {
    const ParameterSnapshot& snapshot = parameters_.read();
    task_.adopt(snapshot.parameters, snapshot.version);
    parameterVersion_ = snapshot.version;
    RuntimeEvent event;
    event.kind = RuntimeEvent::Kind::ParametersAdopted;
    event.time = task_.time();
    event.parameterVersion = snapshot.version;
    pushEvent(event);
  }
  WorkerCommand command;
  while (commands_.pop(command)) task_.command(command);

  TickContext context;
  context.tick = current_.ticks;
  context.period = static_cast<double>(periodNs_) * 1e-9;
  context.measuredPeriod = measuredPeriod;
  context.deadlineMissStreak = streak_;
  context.deadlineMissLimit = options_.deadlineMissLimit;

  runTaskTick(task_, context, parameterVersion_, late, record_);
  record_.execution = static_cast<double>(monotonicNow() - startNs) * 1e-9;
  for (auto& ring : telemetry_) ring->push(record_);

  const std::int64_t executionNs = monotonicNow() - startNs;
  execution_.record(executionNs);
  const double executionSeconds = static_cast<double>(executionNs) * 1e-9;
  current_.longestTick = std::max(current_.longestTick, executionSeconds);
  if (static_cast<double>(executionNs) > options_.stallPeriods * static_cast<double>(periodNs_))
    ++current_.stalls;
  ++current_.ticks;
  tickStartNs_.store(0, std::memory_order_relaxed);
}

}  // namespace handover::app
