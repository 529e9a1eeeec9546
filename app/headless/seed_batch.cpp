// Seed batches: the seed specs, the worker threads that share them out (stopping on cancel or the
// first error), the batch summary with its Wilson interval, and the JSON report.
#include "headless/seed_batch.hpp"

#include <QDir>
#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>

#include "headless/recording_observer.hpp"

#ifndef HANDOVER_VERSION
#define HANDOVER_VERSION "unknown"
#endif

namespace handover::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kBatchTimingJitter = 0.2;  // s, receiver events, when the scenario has none
constexpr double kWilsonZ = 1.96;           // 95 %

QJsonValue jsonNumber(double value) {
  return std::isfinite(value) ? QJsonValue(value) : QJsonValue(QJsonValue::Null);
}

QJsonValue jsonFailure(FailureKind kind) {
  const char* name = failureKindName(kind);
  return name != nullptr ? QJsonValue(QString::fromLatin1(name)) : QJsonValue(QJsonValue::Null);
}

QJsonObject runJson(const RunResult& run) {
  QJsonObject object;
  object[QStringLiteral("scenario")] = QString::fromStdString(run.scenario);
  object[QStringLiteral("seed")] = static_cast<qint64>(run.seed);
  object[QStringLiteral("recording")] = run.recording.empty()
                                            ? QJsonValue(QJsonValue::Null)
                                            : QJsonValue(QString::fromStdString(run.recording));
  object[QStringLiteral("success")] = run.success;
  object[QStringLiteral("failure")] = jsonFailure(run.failure);
  object[QStringLiteral("simulated_time_s")] = jsonNumber(run.simulatedTime);
  object[QStringLiteral("wall_time_s")] = jsonNumber(run.wallTime);
  QJsonArray phases;
  for (const PhaseScore& phase : run.phases) {
    QJsonObject p;
    p[QStringLiteral("phase")] = QString::fromLatin1(handoverPhaseName(phase.phase));
    p[QStringLiteral("started")] = phase.started;
    p[QStringLiteral("success")] = phase.success;
    p[QStringLiteral("failure")] = jsonFailure(phase.failure);
    p[QStringLiteral("start_time_s")] = jsonNumber(phase.started ? phase.startTime : kNaN);
    p[QStringLiteral("end_time_s")] = jsonNumber(phase.started ? phase.endTime : kNaN);
    phases.append(p);
  }
  object[QStringLiteral("phases")] = phases;
  QJsonObject metrics;
  for (const MetricValue& metric : run.metrics) {
    metrics[QString::fromStdString(metric.key)] = jsonNumber(metric.value);
  }
  object[QStringLiteral("metrics")] = metrics;
  QJsonArray transitions;
  for (const TransitionEntry& t : run.transitions) {
    QJsonObject entry;
    entry[QStringLiteral("time")] = t.time;
    entry[QStringLiteral("robot")] = t.robot;
    entry[QStringLiteral("machine")] = QString::fromUtf8(t.machine);
    entry[QStringLiteral("from")] = QString::fromUtf8(t.from);
    entry[QStringLiteral("to")] = QString::fromUtf8(t.to);
    entry[QStringLiteral("guard")] = QString::fromUtf8(t.guard);
    transitions.append(entry);
  }
  object[QStringLiteral("transitions")] = transitions;
  object[QStringLiteral("transitions_dropped")] = run.droppedTransitions;
  return object;
}

// Centre and half-width of the Wilson score interval.
std::pair<double, double> wilsonInterval(int successes, int n) {
  const double p = static_cast<double>(successes) / n;
  const double z2n = kWilsonZ * kWilsonZ / n;
  const double centre = (p + 0.5 * z2n) / (1.0 + z2n);
  const double half = kWilsonZ / (1.0 + z2n) * std::sqrt(p * (1.0 - p) / n + 0.25 * z2n / n);
  return {centre, half};
}

}  // namespace

double wilsonLow(int successes, int n) {
  if (n <= 0 || successes <= 0) return 0.0;  // exactly 0 for 0 successes
  const auto [centre, half] = wilsonInterval(std::min(successes, n), n);
  return std::clamp(centre - half, 0.0, 1.0);
}

double wilsonHigh(int successes, int n) {
  if (n <= 0 || successes >= n) return 1.0;  // exactly 1 when every run succeeded
  const auto [centre, half] = wilsonInterval(std::max(successes, 0), n);
  return std::clamp(centre + half, 0.0, 1.0);
}

std::vector<drivers::sim::ScenarioSpec> seedBatchScenarios(const SeedBatchOptions& options) {
  std::vector<drivers::sim::ScenarioSpec> specs;
  for (int i = 0; i < options.seeds; ++i) {
    drivers::sim::ScenarioSpec spec = options.scenario;
    spec.seed = options.firstSeed + static_cast<std::uint64_t>(i);
    if (options.seeds > 1 && spec.receiver.enabled && spec.receiver.timingJitter == 0.0) {
      spec.receiver.timingJitter = kBatchTimingJitter;
    }
    specs.push_back(std::move(spec));
  }
  return specs;
}

SeedBatchResult runSeedBatch(const SeedBatchOptions& options,
                             const std::shared_ptr<const core::LimitSurfaceCurves>& curves,
                             const std::function<void(const SeedBatchProgress&)>& progress,
                             const std::atomic<bool>* cancel) {
  SeedRunObserverFactory observers;
  if (!options.recordFolder.isEmpty()) {
    if (!QDir().mkpath(options.recordFolder)) {
      throw RecordingError(options.recordFolder.toStdString() +
                           ": cannot create the batch's recording folder");
    }
    const QDir folder(options.recordFolder);
    observers = [folder, scenarioFile = options.scenarioFile](
                    int /*index*/, const drivers::sim::ScenarioSpec& spec) {
      SeedRunObserver observed;
      observed.recordingPath =
          folder.filePath(QStringLiteral("run_%1.csv").arg(static_cast<qulonglong>(spec.seed)));
      observed.observer = std::make_unique<RecordingObserver>(observed.recordingPath, scenarioFile);
      return observed;
    };
  }
  return runSeedBatchWithObservers(options, curves, observers, progress, cancel);
}

SeedBatchResult runSeedBatchWithObservers(
    const SeedBatchOptions& options, const std::shared_ptr<const core::LimitSurfaceCurves>& curves,
    const SeedRunObserverFactory& observers,
    const std::function<void(const SeedBatchProgress&)>& progress,
    const std::atomic<bool>* cancel) {
  const std::vector<drivers::sim::ScenarioSpec> specs = seedBatchScenarios(options);
  const int total = static_cast<int>(specs.size());
  std::vector<RunResult> runsBySeed(
      specs.size());  // sized once: a finished run's address is stable
  std::vector<bool> runFinished(specs.size(), false);
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex lock;  // guards finished, runFinished, firstError and the progress calls
  int finished = 0;
  std::exception_ptr firstError;
  const auto cancelled = [cancel] {
    return cancel != nullptr && cancel->load(std::memory_order_relaxed);
  };

  auto worker = [&] {
    while (!failed.load() && !cancelled()) {
      const int i = next++;
      if (i >= total) return;
      try {
        SeedRunObserver observed;
        if (observers) observed = observers(i, specs[static_cast<std::size_t>(i)]);
        RunResult run = runScenarioOnce(specs[static_cast<std::size_t>(i)], options.parameters,
                                        curves, observed.observer.get());
        if (observed.observer) run.recording = observed.recordingPath.toStdString();
        const std::lock_guard<std::mutex> guard(lock);
        runsBySeed[static_cast<std::size_t>(i)] = std::move(run);
        runFinished[static_cast<std::size_t>(i)] = true;
        ++finished;
        if (progress) progress({finished, total, &runsBySeed[static_cast<std::size_t>(i)]});
      } catch (...) {
        const std::lock_guard<std::mutex> guard(lock);
        if (!firstError) firstError = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  const int jobs = std::clamp(options.jobs, 1, std::max(total, 1));
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
    for (std::thread& thread : threads) thread.join();
  }
  if (firstError) std::rethrow_exception(firstError);

  SeedBatchResult result;
  for (std::size_t i = 0; i < runsBySeed.size(); ++i) {
    if (runFinished[i]) result.runs.push_back(std::move(runsBySeed[i]));
  }
  result.cancelled = static_cast<int>(result.runs.size()) < total;  // only cancel skips runs
  for (const RunResult& run : result.runs) {
    if (run.success) {
      ++result.successes;
    } else {
      ++result.failures[failureKindName(run.failure)];
    }
  }
  result.metrics = summarizeMetrics(result.runs);
  const int n = static_cast<int>(result.runs.size());
  result.successRate = n == 0 ? 0.0 : static_cast<double>(result.successes) / n;
  result.successRateLow = wilsonLow(result.successes, n);
  result.successRateHigh = wilsonHigh(result.successes, n);
  result.receiverTimingJitter = specs.empty() ? 0.0 : specs.front().receiver.timingJitter;
  return result;
}

QJsonObject seedBatchReport(const SeedBatchOptions& options, const SeedBatchResult& result,
                            const QJsonObject& parameterJson) {
  const drivers::sim::ScenarioSpec& base = options.scenario;
  QJsonObject root;
  root[QStringLiteral("software")] =
      QJsonObject{{QStringLiteral("name"), QStringLiteral("handover-studio")},
                  {QStringLiteral("version"), QStringLiteral(HANDOVER_VERSION)}};
  root[QStringLiteral("scenario")] = QJsonObject{
      {QStringLiteral("name"), QString::fromStdString(base.name)},
      {QStringLiteral("file"), options.scenarioFile},
      {QStringLiteral("task"), QString::fromLatin1(drivers::sim::taskKindName(base.task))},
      {QStringLiteral("object"), QString::fromStdString(base.object.id)},
      {QStringLiteral("duration_s"), base.duration},
      {QStringLiteral("first_seed"), static_cast<qint64>(options.firstSeed)},
      {QStringLiteral("seeds"), options.seeds},
      {QStringLiteral("receiver_timing_jitter_s"), result.receiverTimingJitter}};
  root[QStringLiteral("parameters")] = parameterJson;
  QJsonArray runArray;
  for (const RunResult& run : result.runs) runArray.append(runJson(run));
  root[QStringLiteral("runs")] = runArray;
  QJsonObject failureCounts;
  for (const auto& [kind, count] : result.failures) {
    failureCounts[QString::fromStdString(kind)] = count;
  }
  QJsonObject metricSummaries;
  for (const MetricSummary& s : result.metrics) {
    metricSummaries[QString::fromStdString(s.key)] = QJsonObject{
        {QStringLiteral("mean"), jsonNumber(s.mean)}, {QStringLiteral("std"), jsonNumber(s.std)},
        {QStringLiteral("ci95"), jsonNumber(s.ci95)}, {QStringLiteral("min"), jsonNumber(s.min)},
        {QStringLiteral("max"), jsonNumber(s.max)},   {QStringLiteral("n"), s.n}};
  }
  root[QStringLiteral("summary")] =
      QJsonObject{{QStringLiteral("runs"), static_cast<int>(result.runs.size())},
                  {QStringLiteral("successes"), result.successes},
                  {QStringLiteral("success_rate"), result.successRate},
                  {QStringLiteral("success_rate_ci95"),
                   QJsonArray{result.successRateLow, result.successRateHigh}},
                  {QStringLiteral("cancelled"), result.cancelled},
                  {QStringLiteral("failures"), failureCounts},
                  {QStringLiteral("metrics"), metricSummaries}};
  return root;
}

}  // namespace handover::app
