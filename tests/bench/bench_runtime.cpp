// Worker loop timing: real-time mode at 500 Hz and 1 kHz with a light synthetic task and with the
// handover task on the simulated world (period p99/max, execution p99/max, overruns as counters;
// reported, never asserted), and the lockstep loop's own overhead per tick. Real-time duration:
// HANDOVER_BENCH_RUNTIME_SECONDS (default 60); SCHED_FIFO is requested unless
// HANDOVER_BENCH_REALTIME=0; mlockall only with HANDOVER_BENCH_MLOCK=1.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <QDir>
#include <memory>

#include "app/config/object_database.hpp"
#include "app/config/parameter_schema.hpp"
#include "app/config/scenario_file.hpp"
#include "app/runtime/worker.hpp"
#include "app/task/sim_handover_task.hpp"
#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR, HANDOVER_TARGET_DIR
#include "core/contact/limit_surface.hpp"

namespace {

using namespace handover::app;

double envSeconds() {
  const char* text = std::getenv("HANDOVER_BENCH_RUNTIME_SECONDS");
  if (text == nullptr) return 60.0;
  const double seconds = std::atof(text);
  return seconds > 0.0 ? seconds : 60.0;
}

bool envFlag(const char* name, bool fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr) return fallback;
  return std::strcmp(text, "0") != 0;
}

// A few microseconds of arithmetic per tick, a record and, now and then, an event.
class SyntheticTask : public TickTask {
 public:
  std::uint64_t finishAfter = 0;
  int work = 200;

  void tick(const TickContext& context, TelemetryRecord& record) noexcept override {
    double x = state_;
    for (int i = 0; i < work; ++i) x = std::sin(x + 0.001 * i) + 1.0;
    state_ = x;
    record.robots[0].gripForce = x;
    record.robots[0].slipVelocity = context.measuredPeriod;
    if (ticks_ % 500 == 0) {
      RuntimeEvent event;
      event.time = time_;
      publishEvent(event);
    }
    ++ticks_;
    time_ += context.period;
  }
  void adopt(const handover::core::ControlParameters&, std::uint32_t) noexcept override {}
  void command(const WorkerCommand&) noexcept override {}
  bool finished() const noexcept override { return finishAfter != 0 && ticks_ >= finishAfter; }
  double time() const noexcept override { return time_; }

 private:
  std::uint64_t ticks_ = 0;
  double time_ = 0.0;
  double state_ = 0.5;
};

// A consumer draining the telemetry and event rings at ~50 Hz, as the GUI would; counts the
// state-machine transitions it sees.
int drainRings(Worker& worker) {
  TelemetryRecord record;
  while (worker.telemetry().pop(record)) benchmark::DoNotOptimize(record.tick);
  RuntimeEvent event;
  int transitions = 0;
  while (worker.events().pop(event)) {
    if (event.kind == RuntimeEvent::Kind::Transition) ++transitions;
  }
  return transitions;
}

// The handover task on the simulated world (the H2R → R2H handover of object A, the camera
// pipeline in its vision thread), kept ticking until `seconds` of its clock have passed: once
// the handover has ended the robot holds the object, so the plant and the controller still run
// every tick.
class SimulatedWorldTask : public TickTask {
 public:
  SimulatedWorldTask(double rate, double seconds) : seconds_(seconds) {
    const QDir resources(QString::fromUtf8(HANDOVER_RESOURCE_DIR));
    const auto objects = ObjectDatabase::load(resources.filePath(QStringLiteral("objects.json")));
    handover::drivers::sim::ScenarioSpec scenario = loadScenario(
        resources.filePath(QStringLiteral("scenarios/h2r_r2h_object_A.json")), objects);
    scenario.duration = seconds + 1.0;
    handover::core::ControlParameters parameters =
        ParameterSchema::load(resources.filePath(QStringLiteral("parameters.json"))).defaults();
    parameters.loopRate = rate;
    SimTaskOptions options;
    options.vision.mode = VisionMode::Thread;  // the camera pipeline on its own thread, as live
    inner_ = std::make_unique<SimHandoverTask>(
        scenario, parameters, std::make_shared<const handover::core::LimitSurfaceCurves>(4.0),
        options);
    inner_->setEventSink(
        [](void* self, const RuntimeEvent& event) {
          static_cast<SimulatedWorldTask*>(self)->forward(event);
          return true;
        },
        this);
  }
  void tick(const TickContext& context, TelemetryRecord& record) noexcept override {
    inner_->tick(context, record);
  }
  void adopt(const handover::core::ControlParameters& p, std::uint32_t v) noexcept override {
    inner_->adopt(p, v);
  }
  void command(const WorkerCommand& c) noexcept override { inner_->command(c); }
  void betweenTicks() noexcept override { inner_->betweenTicks(); }
  bool finished() const noexcept override { return inner_->time() >= seconds_; }
  double time() const noexcept override { return inner_->time(); }

 private:
  void forward(const RuntimeEvent& event) noexcept { publishEvent(event); }
  double seconds_;
  std::unique_ptr<SimHandoverTask> inner_;
};

template <typename MakeTask>
void runRealTime(benchmark::State& state, MakeTask makeTask) {
  const double rate = static_cast<double>(state.range(0));
  const double seconds = envSeconds();
  LoopStatistics statistics;
  RealtimeReport report;
  int transitions = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto task = makeTask(rate, seconds);
    state.ResumeTiming();
    WorkerOptions options;
    options.rate = rate;
    options.mode = LoopMode::RealTime;
    options.realtimePriority = envFlag("HANDOVER_BENCH_REALTIME", true);
    options.lockMemory = envFlag("HANDOVER_BENCH_MLOCK", false);
    Worker worker(*task, options);
    worker.start();
    report = worker.realtimeReport();
    while (!worker.finished()) {
      transitions += drainRings(worker);
      timespec pause{0, 20'000'000};
      nanosleep(&pause, nullptr);
    }
    worker.stop();
    transitions += drainRings(worker);
    statistics = worker.statistics();
  }
  state.counters["transitions"] = transitions;
  state.counters["ticks"] = static_cast<double>(statistics.ticks);
  state.counters["period_mean_us"] = statistics.period.mean * 1e6;
  state.counters["period_min_us"] = statistics.period.min * 1e6;
  state.counters["period_p99_us"] = statistics.period.p99 * 1e6;
  state.counters["period_max_us"] = statistics.period.max * 1e6;
  state.counters["exec_p99_us"] = statistics.execution.p99 * 1e6;
  state.counters["exec_max_us"] = statistics.execution.max * 1e6;
  state.counters["overruns"] = static_cast<double>(statistics.overruns);
  state.counters["skipped"] = static_cast<double>(statistics.skippedPeriods);
  state.counters["max_streak"] = statistics.longestMissStreak;
  state.counters["fifo"] = report.fifoGranted ? 1.0 : 0.0;
  state.counters["mlock"] = report.memoryLocked ? 1.0 : 0.0;
  state.SetLabel(report.message);
}

void BM_RealTimeLoop(benchmark::State& state) {
  runRealTime(state, [](double rate, double seconds) {
    auto task = std::make_unique<SyntheticTask>();
    task->finishAfter = static_cast<std::uint64_t>(std::llround(seconds * rate));
    return task;
  });
}
BENCHMARK(BM_RealTimeLoop)
    ->Arg(500)
    ->Arg(1000)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RealTimeSimulatedWorld(benchmark::State& state) {
  runRealTime(state, [](double rate, double seconds) {
    return std::make_unique<SimulatedWorldTask>(rate, seconds);
  });
}
BENCHMARK(BM_RealTimeSimulatedWorld)
    ->Arg(500)
    ->Arg(1000)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The loop itself in lockstep (adopt check, command drain, record reset and publish, statistics)
// around a task that does nothing: the per-tick cost the worker adds.
class EmptyTask : public TickTask {
 public:
  std::uint64_t finishAfter = 0;
  std::uint64_t ticks = 0;
  void tick(const TickContext&, TelemetryRecord& record) noexcept override {
    record.robots[0].gripForce = static_cast<double>(ticks);
    ++ticks;
  }
  void adopt(const handover::core::ControlParameters&, std::uint32_t) noexcept override {}
  void command(const WorkerCommand&) noexcept override {}
  bool finished() const noexcept override { return ticks >= finishAfter; }
  double time() const noexcept override { return static_cast<double>(ticks) * 0.002; }
};

void BM_LockstepTickOverhead(benchmark::State& state) {
  constexpr std::int64_t kBatch = 1000;
  EmptyTask task;
  WorkerOptions options;
  options.mode = LoopMode::Lockstep;
  options.telemetryCapacity = 2 * kBatch;
  Worker worker(task, options);
  while (state.KeepRunningBatch(kBatch)) {
    task.finishAfter += kBatch;
    worker.runUntilFinished();
    state.PauseTiming();
    drainRings(worker);
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LockstepTickOverhead)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
