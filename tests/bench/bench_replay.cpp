// Replay re-run time, what the window's "replay with this change" waits for: the shipped H2R → R2H
// scenario with object A recorded once (headless lockstep run, RecordingObserver), read back,
// then replayed with ψ_z (fsm.lift_threshold) nudged every iteration. Counters median_ms and
// p99_ms per replay; read_ms, the readRecording time of the same file (median of its own
// benchmark, and once in the set-up for the replay one).
// HANDOVER_BENCH_REPLAY_SECONDS (default 60) sets the recorded duration and
// HANDOVER_BENCH_REPLAY_ITERATIONS (default 50) the timed iterations (the ctest smoke run: short).
#include <benchmark/benchmark.h>

#include <QDir>
#include <QTemporaryDir>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <vector>

#include "app/config/object_database.hpp"
#include "app/config/parameter_schema.hpp"
#include "app/config/scenario_file.hpp"
#include "app/headless/headless_runner.hpp"
#include "app/headless/recording_observer.hpp"
#include "app/recording/recording_reader.hpp"
#include "app/recording/replay.hpp"
#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR, HANDOVER_TARGET_DIR

namespace {

using namespace handover;
using Clock = std::chrono::steady_clock;

double environmentNumber(const char* name, double fallback) {
  const char* text = std::getenv(name);
  const double value = text != nullptr ? std::atof(text) : 0.0;
  return value > 0.0 ? value : fallback;
}

std::int64_t iterations() {
  return static_cast<std::int64_t>(environmentNumber("HANDOVER_BENCH_REPLAY_ITERATIONS", 50));
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * (values.size() - 1));
  return values[index];
}

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The recorded run, made on first use and kept for the process.
struct RecordedRun {
  QTemporaryDir folder;
  QString csvPath;
  app::Recording recording;
  double readSeconds = 0.0;  // the first readRecording of it
};

const RecordedRun& recordedRun() {
  static const std::unique_ptr<RecordedRun> run = [] {
    auto made = std::make_unique<RecordedRun>();
    const QDir resources(QString::fromUtf8(HANDOVER_RESOURCE_DIR));
    const auto objects =
        app::ObjectDatabase::load(resources.filePath(QStringLiteral("objects.json")));
    const QString scenarioFile =
        resources.filePath(QStringLiteral("scenarios/h2r_r2h_object_A.json"));
    drivers::sim::ScenarioSpec spec = app::loadScenario(scenarioFile, objects);
    spec.duration = environmentNumber("HANDOVER_BENCH_REPLAY_SECONDS", spec.duration);
    const core::ControlParameters parameters =
        app::ParameterSchema::load(resources.filePath(QStringLiteral("parameters.json")))
            .defaults();
    made->csvPath = made->folder.filePath(QStringLiteral("run.csv"));
    app::RecordingObserver observer(made->csvPath, scenarioFile);
    app::runScenarioOnce(
        spec, parameters,
        std::make_shared<const core::LimitSurfaceCurves>(parameters.pressureExponent), &observer);
    const auto start = Clock::now();
    made->recording = app::readRecording(made->csvPath);
    made->readSeconds = secondsSince(start);
    return made;
  }();
  return *run;
}

void BM_ReadRecording(benchmark::State& state) {
  const RecordedRun& run = recordedRun();
  std::vector<double> times;
  for (auto _ : state) {
    const auto start = Clock::now();
    const app::Recording recording = app::readRecording(run.csvPath);
    times.push_back(secondsSince(start));
    benchmark::DoNotOptimize(recording.records.size());
  }
  state.counters["median_ms"] = quantile(times, 0.5) * 1e3;
  state.counters["p99_ms"] = quantile(times, 0.99) * 1e3;
  state.counters["rows"] = static_cast<double>(run.recording.records.size());
}
BENCHMARK(BM_ReadRecording)->Unit(benchmark::kMillisecond)->Iterations(iterations() / 5 + 1);

void BM_ReplayRerunAfterOneChange(benchmark::State& state) {
  const RecordedRun& run = recordedRun();
  app::ReplayOptions options = app::recordedReplayOptions(run.recording);
  const double recordedLift = options.parameters.liftThreshold;
  std::vector<double> times;
  int changed = 0;  // replays whose transitions differ from the recording
  for (auto _ : state) {
    // A slider step: ψ_z ± a few centinewtons, a different value every time.
    const int step = static_cast<int>(times.size() % 10) - 5;
    options.parameters.liftThreshold = recordedLift + 0.01 * (step >= 0 ? step + 1 : step);
    const auto start = Clock::now();
    const app::ReplayResult result = app::replayRecording(run.recording, options);
    times.push_back(secondsSince(start));
    changed += result.moved + result.appeared + result.disappeared > 0 ? 1 : 0;
    benchmark::DoNotOptimize(result.records.data());
  }
  state.counters["median_ms"] = quantile(times, 0.5) * 1e3;
  state.counters["p99_ms"] = quantile(times, 0.99) * 1e3;
  state.counters["read_ms"] = run.readSeconds * 1e3;
  state.counters["rows"] = static_cast<double>(run.recording.records.size());
  state.counters["changed_runs"] = changed;
}
BENCHMARK(BM_ReplayRerunAfterOneChange)->Unit(benchmark::kMillisecond)->Iterations(iterations());

}  // namespace

BENCHMARK_MAIN();
