// Study throughput, what a researcher's sweep waits for: runs per minute of the shipped 60 s
// H2R → R2H scenario of object A (camera-driven servo, every handover scored) on one and on two
// threads, as `handover-studio --study` runs them (runStudy). Counters runs_per_minute,
// runs_per_minute_per_core (jobs 2: per thread) and successes (of the runs).
// HANDOVER_BENCH_STUDY_RUNS (default 8) runs per measurement, HANDOVER_BENCH_STUDY_SECONDS (default
// 60) the scenario's duration (the ctest smoke run: short).
#include <benchmark/benchmark.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <chrono>
#include <cstdlib>
#include <memory>

#include "app/study/study_report.hpp"
#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR

namespace {

using namespace handover;

double environmentNumber(const char* name, double fallback) {
  const char* text = std::getenv(name);
  const double value = text != nullptr ? std::atof(text) : 0.0;
  return value > 0.0 ? value : fallback;
}

// A study of the shipped scenario without a grid: `runs` seeds.
app::StudySpec throughputStudy(const QTemporaryDir& folder, int runs, double seconds) {
  const QJsonObject study{
      {QStringLiteral("study"), QStringLiteral("throughput")},
      {QStringLiteral("scenarios"), QJsonArray{QStringLiteral("h2r_r2h_object_A.json")}},
      {QStringLiteral("seeds"), runs},
      {QStringLiteral("duration_s"), seconds}};
  const QString path = folder.filePath(QStringLiteral("throughput.json"));
  QFile file(path);
  if (file.open(QIODevice::WriteOnly)) file.write(QJsonDocument(study).toJson());
  file.close();
  return app::loadStudy(path, QString::fromUtf8(HANDOVER_RESOURCE_DIR));
}

void StudyThroughput(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  const int runs = static_cast<int>(environmentNumber("HANDOVER_BENCH_STUDY_RUNS", 8));
  const double seconds = environmentNumber("HANDOVER_BENCH_STUDY_SECONDS", 60.0);
  QTemporaryDir folder;
  const app::StudySpec study = throughputStudy(folder, runs, seconds);
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  double wall = 0.0;
  int finished = 0;
  int successes = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const app::StudyResult result = app::runStudy(study, {1, 1}, jobs, curves);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    finished += static_cast<int>(result.runs.size());
    for (const app::StudyRunResult& run : result.runs) successes += run.run.success ? 1 : 0;
    benchmark::DoNotOptimize(result.runs.data());
  }
  const double perMinute = wall > 0.0 ? 60.0 * finished / wall : 0.0;
  state.counters["runs_per_minute"] = perMinute;
  state.counters["runs_per_minute_per_core"] = perMinute / jobs;
  state.counters["simulated_s_per_run"] = seconds;
  state.counters["successes"] = successes;  // a faster run that fails its handovers is no gain
}
// CPU time of the whole process (the runs' threads too), wall time per run set.
BENCHMARK(StudyThroughput)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
