// Seed batches: the seed specs, the worker threads that share them out (stopping on cancel or the
// first error), the batch summary with its Wilson interval, and the JSON report.
#include "app/headless/seed_batch.hpp"

#include <QDir>
#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <mutex>
#include <utility>

#include "app/headless/parallel_runs.hpp"
#include "app/headless/recording_observer.hpp"

#ifndef HANDOVER_VERSION
#define HANDOVER_VERSION "unknown"
#endif

namespace handover::app {
namespace {

constexpr double kBatchTimingJitter = 0.2;  // s, receiver events, when the scenario has none
constexpr double kWilsonZ = 1.96;           // 95 %

QJsonValue jsonFailure(FailureKind kind) {
  const char* name = failureKindName(kind);
  return name != nullptr ? QJsonValue(QString::fromLatin1(name)) : QJsonValue(QJsonValue::Null);
}

}  // namespace

QJsonValue reportNumber(double value) {
  return std::isfinite(value) ? QJsonValue(value) : QJsonValue(QJsonValue::Null);
}

QJsonObject metricSummaryJson(const MetricSummary& s) {
  return QJsonObject{
      {QStringLiteral("mean"), reportNumber(s.mean)}, {QStringLiteral("std"), reportNumber(s.std)},
      {QStringLiteral("ci95"), reportNumber(s.ci95)}, {QStringLiteral("min"), reportNumber(s.min)},
      {QStringLiteral("max"), reportNumber(s.max)},   {QStringLiteral("n"), s.n}};
}

QJsonObject runResultJson(const RunResult& run, bool withTransitions) {
  QJsonObject object;
  object[QStringLiteral("scenario")] = QString::fromStdString(run.scenario);
  object[QStringLiteral("seed")] = static_cast<qint64>(run.seed);
  object[QStringLiteral("recording")] = run.recording.empty()
                                            ? QJsonValue(QJsonValue::Null)
                                            : QJsonValue(QString::fromStdString(run.recording));
  object[QStringLiteral("success")] = run.success;
  object[QStringLiteral("failure")] = jsonFailure(run.failure);
  object[QStringLiteral("simulated_time_s")] = reportNumber(run.simulatedTime);
  object[QStringLiteral("wall_time_s")] = reportNumber(run.wallTime);
  QJsonArray phases;
  for (const PhaseScore& phase : run.phases) {
    QJsonObject p;
    p[QStringLiteral("phase")] = QString::fromLatin1(handoverPhaseName(phase.phase));
    p[QStringLiteral("started")] = phase.started;
    p[QStringLiteral("success")] = phase.success;
    p[QStringLiteral("failure")] = jsonFailure(phase.failure);
    p[QStringLiteral("start_time_s")] = reportNumber(phase.started ? phase.startTime : kNaN);
    p[QStringLiteral("end_time_s")] = reportNumber(phase.started ? phase.endTime : kNaN);
    phases.append(p);
  }
  object[QStringLiteral("phases")] = phases;
  QJsonObject metrics;
  for (const MetricValue& metric : run.metrics) {
    metrics[QString::fromStdString(metric.key)] = reportNumber(metric.value);
  }
  object[QStringLiteral("metrics")] = metrics;
  if (!run.notes.empty()) {  // what the controller refused and why (e.g. a force noise hold)
    QJsonArray notes;
    for (const std::string& note : run.notes) notes.append(QString::fromStdString(note));
    object[QStringLiteral("notes")] = notes;
  }
  if (!run.operatorScript.empty()) {  // as --operator takes it, to repeat the run by hand
    object[QStringLiteral("operator")] = QString::fromStdString(run.operatorScript);
  }
  if (!withTransitions) return object;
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

RunResult runResultFromJson(const QJsonObject& object) {
  RunResult run;
  run.scenario = object.value(QStringLiteral("scenario")).toString().toStdString();
  run.seed = static_cast<std::uint64_t>(object.value(QStringLiteral("seed")).toInteger());
  run.success = object.value(QStringLiteral("success")).toBool();
  const QString failure = object.value(QStringLiteral("failure")).toString();
  run.failure = FailureKind::None;
  for (const FailureKind kind : kFailureKinds) {
    if (failure == QLatin1String(failureKindName(kind))) run.failure = kind;
  }
  const QJsonObject metrics = object.value(QStringLiteral("metrics")).toObject();
  for (auto it = metrics.begin(); it != metrics.end(); ++it) {
    run.metrics.push_back(
        {it.key().toStdString(), it.value().isDouble() ? it.value().toDouble() : kNaN});
  }
  run.simulatedTime = object.value(QStringLiteral("simulated_time_s")).toDouble(kNaN);
  run.wallTime = object.value(QStringLiteral("wall_time_s")).toDouble(kNaN);
  for (const QJsonValue note : object.value(QStringLiteral("notes")).toArray()) {
    run.notes.push_back(note.toString().toStdString());
  }
  return run;
}

namespace {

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

drivers::sim::ScenarioSpec seedBatchScenario(const drivers::sim::ScenarioSpec& base,
                                             std::uint64_t firstSeed, int index, int seeds) {
  drivers::sim::ScenarioSpec spec = base;
  spec.seed = firstSeed + static_cast<std::uint64_t>(index);
  if (seeds > 1 && spec.receiver.enabled && spec.receiver.timingJitter == 0.0) {
    spec.receiver.timingJitter = kBatchTimingJitter;
  }
  return spec;
}

std::vector<drivers::sim::ScenarioSpec> seedBatchScenarios(const SeedBatchOptions& options) {
  std::vector<drivers::sim::ScenarioSpec> specs;
  for (int i = 0; i < options.seeds; ++i) {
    specs.push_back(seedBatchScenario(options.scenario, options.firstSeed, i, options.seeds));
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
  std::mutex lock;  // guards finished, runFinished and the progress calls
  int finished = 0;
  runIndicesInParallel(
      total, options.jobs,
      [&](int i) {
        const auto at = static_cast<std::size_t>(i);
        SeedRunObserver observed;
        if (observers) observed = observers(i, specs[at]);
        OperatorScript drawn;
        const OperatorScript* script = options.operatorScript.get();
        if (options.randomOperator && options.operatorSchema) {
          drawn = OperatorScript::random(specs[at].seed, specs[at].duration,
                                         *options.operatorSchema, options.parameters);
          script = &drawn;
        }
        RunResult run = runScenarioOnce(specs[at], options.parameters, curves,
                                        observed.observer.get(), nullptr, script);
        if (observed.observer) run.recording = observed.recordingPath.toStdString();
        const std::lock_guard<std::mutex> guard(lock);
        runsBySeed[at] = std::move(run);
        runFinished[at] = true;
        ++finished;
        if (progress) progress({finished, total, &runsBySeed[at]});
      },
      [cancel] { return cancel != nullptr && cancel->load(std::memory_order_relaxed); });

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
  result.objectKept = objectKeptSummary(result.runs);
  return result;
}

namespace {
bool endsWith(const std::string& text, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  return text.size() >= n && text.compare(text.size() - n, n, suffix) == 0;
}
}  // namespace

ObjectKeptSummary objectKeptSummary(const std::vector<RunResult>& runs) {
  ObjectKeptSummary summary;
  for (const RunResult& run : runs) {
    double deficitTime = 0.0, worstDeficit = 0.0, slide = 0.0, turn = 0.0;
    for (const MetricValue& m : run.metrics) {
      if (!std::isfinite(m.value)) continue;
      if (endsWith(m.key, ".grip_deficit_time_s")) deficitTime = std::max(deficitTime, m.value);
      if (endsWith(m.key, ".worst_grip_deficit_N")) worstDeficit = std::max(worstDeficit, m.value);
      if (endsWith(m.key, ".slide_outside_release_m")) slide = std::max(slide, m.value);
      if (endsWith(m.key, ".turn_after_release_rad")) turn = std::max(turn, m.value);
    }
    if (deficitTime > 0.0) ++summary.runsWithGripDeficit;
    summary.gripDeficitTime = std::max(summary.gripDeficitTime, deficitTime);
    summary.worstGripDeficit = std::max(summary.worstGripDeficit, worstDeficit);
    if (slide > kSlideLimit) ++summary.runsWithSlide;
    summary.largestSlide = std::max(summary.largestSlide, slide);
    summary.largestReceivedTurn = std::max(summary.largestReceivedTurn, turn);
    if (run.failure == FailureKind::Drop) ++summary.drops;
  }
  return summary;
}

std::string objectKeptText(const ObjectKeptSummary& s) {
  char deficit[96] = "";
  if (s.runsWithGripDeficit > 0) {
    std::snprintf(deficit, sizeof deficit, " (longest %.3f s, worst %.2f N)", s.gripDeficitTime,
                  s.worstGripDeficit);
  }
  char text[400];
  std::snprintf(text, sizeof text,
                "object kept: grip under f_nLS past %.0f ms in %d run(s)%s; slid > %.0f mm "
                "outside a release in %d run(s) (largest %.2f mm); turn in the receiver after "
                "the release at most %.3f rad; drops %d",
                1000.0 * kGripLag, s.runsWithGripDeficit, deficit, 1000.0 * kSlideLimit,
                s.runsWithSlide, 1000.0 * s.largestSlide, s.largestReceivedTurn, s.drops);
  return text;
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
  for (const RunResult& run : result.runs) runArray.append(runResultJson(run));
  root[QStringLiteral("runs")] = runArray;
  QJsonObject failureCounts;
  for (const auto& [kind, count] : result.failures) {
    failureCounts[QString::fromStdString(kind)] = count;
  }
  QJsonObject metricSummaries;
  for (const MetricSummary& s : result.metrics) {
    metricSummaries[QString::fromStdString(s.key)] = metricSummaryJson(s);
  }
  root[QStringLiteral("summary")] = QJsonObject{
      {QStringLiteral("runs"), static_cast<int>(result.runs.size())},
      {QStringLiteral("successes"), result.successes},
      {QStringLiteral("success_rate"), result.successRate},
      {QStringLiteral("success_rate_ci95"),
       QJsonArray{result.successRateLow, result.successRateHigh}},
      {QStringLiteral("cancelled"), result.cancelled},
      {QStringLiteral("failures"), failureCounts},
      {QStringLiteral("object_kept"),
       QJsonObject{
           {QStringLiteral("runs_with_grip_deficit"), result.objectKept.runsWithGripDeficit},
           {QStringLiteral("longest_grip_deficit_s"), result.objectKept.gripDeficitTime},
           {QStringLiteral("worst_grip_deficit_N"), result.objectKept.worstGripDeficit},
           {QStringLiteral("runs_slid_over_5mm"), result.objectKept.runsWithSlide},
           {QStringLiteral("largest_slide_m"), result.objectKept.largestSlide},
           {QStringLiteral("largest_turn_in_receiver_rad"), result.objectKept.largestReceivedTurn},
           {QStringLiteral("drops"), result.objectKept.drops}}},
      {QStringLiteral("metrics"), metricSummaries}};
  return root;
}

}  // namespace handover::app
