// Seed batches as a library (headless/seed_batch): short R2H runs of object A on one and two
// threads, the success count and its Wilson interval, cancel from the progress callback,
// recordings in a folder that read back, and a report with the headless command's keys and, for
// the same seeds, its results.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <atomic>
#include <set>
#include <sstream>
#include <string>

#include "app/config/object_database.hpp"
#include "app/config/parameter_schema.hpp"
#include "app/config/scenario_file.hpp"
#include "app/headless/seed_batch.hpp"
#include "app/recording/recording_reader.hpp"
#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR, HANDOVER_TARGET_DIR
#include "command_outcome.hpp"
#include "scenario_files.hpp"

namespace handover::app {
namespace {

const QString kResources = QString::fromUtf8(HANDOVER_RESOURCE_DIR);
// The R2H of the shipped object A scenario from the robot holding the bottle (no camera phase):
// the receiver pulls 11.5 s in and the robot releases at 12.0–12.7 s (seeds 1–24, jittered).
constexpr double kDuration = 14.0;

// The shipped object A scenario as an R2H handover of kDuration seconds, written to `dir`.
QString r2hScenarioFile(const QTemporaryDir& dir) {
  return testing::writeR2hFromHoldingScenario(dir.path(), kDuration);
}

ParameterSchema schema() {
  return ParameterSchema::load(QDir(kResources).filePath(QStringLiteral("parameters.json")));
}

SeedBatchOptions batchOptions(const QString& scenarioFile, std::uint64_t firstSeed, int seeds,
                              int jobs) {
  SeedBatchOptions options;
  const auto objects =
      ObjectDatabase::load(QDir(kResources).filePath(QStringLiteral("objects.json")));
  options.scenario = loadScenario(scenarioFile, objects);
  options.parameters = schema().defaults();
  options.scenarioFile = scenarioFile;
  options.firstSeed = firstSeed;
  options.seeds = seeds;
  options.jobs = jobs;
  return options;
}

std::shared_ptr<const core::LimitSurfaceCurves> curves() {
  static const auto shared = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  return shared;
}

// Every key path of a JSON value ("summary.metrics", "runs[].seed"…); the metric and parameter
// names are values of the scenario, not keys of the format, so they stop at their object.
void keyPaths(const QJsonValue& value, const std::string& prefix, std::set<std::string>& out) {
  if (value.isArray()) {
    for (const QJsonValue& element : value.toArray()) keyPaths(element, prefix + "[]", out);
    return;
  }
  if (!value.isObject()) return;
  if (prefix == "parameters" || prefix == "runs[].metrics" || prefix == "summary.metrics" ||
      prefix == "summary.failures") {
    return;
  }
  const QJsonObject object = value.toObject();
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string path = (prefix.empty() ? "" : prefix + ".") + it.key().toStdString();
    out.insert(path);
    keyPaths(it.value(), path, out);
  }
}

TEST(SeedBatchStatistics, WilsonIntervalOfHandCheckedCounts) {
  // (p + z²/2n ± z √(p(1−p)/n + z²/4n²)) / (1 + z²/n), z = 1.96
  EXPECT_NEAR(wilsonLow(4, 4), 0.5101, 1e-4);
  EXPECT_EQ(wilsonHigh(4, 4), 1.0);
  EXPECT_EQ(wilsonLow(0, 4), 0.0);
  EXPECT_NEAR(wilsonHigh(0, 4), 0.4899, 1e-4);
  EXPECT_NEAR(wilsonLow(5, 10), 0.2366, 1e-4);
  EXPECT_NEAR(wilsonHigh(5, 10), 0.7634, 1e-4);
  EXPECT_NEAR(wilsonLow(3, 4), 0.3006, 1e-4);
  EXPECT_NEAR(wilsonHigh(3, 4), 0.9544, 1e-4);
  EXPECT_EQ(wilsonLow(0, 0), 0.0);  // no runs: nothing is known
  EXPECT_EQ(wilsonHigh(0, 0), 1.0);
}

TEST(SeedBatchLibrary, ScenariosAreSeedsSOnwardWithTheReceiverTimingRandomisedInABatch) {
  QTemporaryDir dir;
  SeedBatchOptions options = batchOptions(r2hScenarioFile(dir), 7, 3, 1);
  ASSERT_EQ(options.scenario.receiver.timingJitter, 0.0);
  const std::vector<drivers::sim::ScenarioSpec> specs = seedBatchScenarios(options);
  ASSERT_EQ(specs.size(), 3u);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    EXPECT_EQ(specs[i].seed, 7 + i);
    EXPECT_EQ(specs[i].receiver.timingJitter, 0.2);
    EXPECT_EQ(specs[i].duration, kDuration);
  }
  options.seeds = 1;
  ASSERT_EQ(seedBatchScenarios(options).size(), 1u);
  EXPECT_EQ(seedBatchScenarios(options)[0].receiver.timingJitter, 0.0);  // a single run as given
}

TEST(SeedBatchLibrary, FourSeedsOnTwoThreadsCountSuccessesAndReportProgressInOrder) {
  QTemporaryDir dir;
  const SeedBatchOptions options = batchOptions(r2hScenarioFile(dir), 11, 4, 2);
  std::vector<int> finishedCounts;
  std::set<std::uint64_t> progressSeeds;
  const SeedBatchResult result =
      runSeedBatch(options, curves(), [&](const SeedBatchProgress& progress) {
        // Serialised by runSeedBatch: a plain vector is safe here.
        finishedCounts.push_back(progress.finished);
        EXPECT_EQ(progress.total, 4);
        ASSERT_NE(progress.last, nullptr);
        progressSeeds.insert(progress.last->seed);
      });
  EXPECT_FALSE(result.cancelled);
  ASSERT_EQ(result.runs.size(), 4u);
  EXPECT_EQ(finishedCounts, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(progressSeeds, (std::set<std::uint64_t>{11, 12, 13, 14}));
  int successes = 0;
  for (std::size_t i = 0; i < result.runs.size(); ++i) {
    const RunResult& run = result.runs[i];
    EXPECT_EQ(run.seed, 11 + i) << "seed order";
    EXPECT_EQ(run.scenario, "short_r2h_A");
    EXPECT_TRUE(run.recording.empty());
    EXPECT_NEAR(run.simulatedTime, kDuration, 0.01);
    EXPECT_TRUE(run.success) << "seed " << run.seed << ": " << failureKindName(run.failure);
    successes += run.success ? 1 : 0;
  }
  EXPECT_EQ(result.successes, successes);
  EXPECT_TRUE(result.failures.empty());
  EXPECT_DOUBLE_EQ(result.successRate, successes / 4.0);
  EXPECT_LE(result.successRateLow, result.successRate);
  EXPECT_GE(result.successRateHigh, result.successRate);
  EXPECT_EQ(result.successRateLow, wilsonLow(successes, 4));
  EXPECT_EQ(result.successRateHigh, wilsonHigh(successes, 4));
  EXPECT_NEAR(result.successRateLow, 0.5101, 1e-4);  // 4 of 4
  EXPECT_EQ(result.successRateHigh, 1.0);
  EXPECT_EQ(result.receiverTimingJitter, 0.2);
  ASSERT_FALSE(result.metrics.empty());
  for (const MetricSummary& s : result.metrics) {
    if (s.key == "r2h.success") {
      EXPECT_EQ(s.n, 4);
      EXPECT_EQ(s.mean, 1.0);
    }
  }
}

TEST(SeedBatchLibrary, CancelFromTheProgressCallbackKeepsTheFinishedRunAndStartsNoOther) {
  QTemporaryDir dir;
  const SeedBatchOptions options = batchOptions(r2hScenarioFile(dir), 1, 3, 1);
  std::atomic<bool> cancel{false};
  int calls = 0;
  const SeedBatchResult result = runSeedBatch(
      options, curves(),
      [&](const SeedBatchProgress&) {
        ++calls;
        cancel = true;
      },
      &cancel);
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(result.cancelled);
  ASSERT_EQ(result.runs.size(), 1u);
  EXPECT_EQ(result.runs[0].seed, 1u);
  int failures = 0;
  for (const auto& [kind, count] : result.failures) failures += count;
  EXPECT_EQ(result.successes + failures, 1);
  const QJsonObject summary =
      seedBatchReport(options, result, {})[QStringLiteral("summary")].toObject();
  EXPECT_TRUE(summary[QStringLiteral("cancelled")].toBool());
  EXPECT_EQ(summary[QStringLiteral("runs")].toInt(), 1);

  // Set before the batch: nothing runs.
  const SeedBatchResult none = runSeedBatch(options, curves(), {}, &cancel);
  EXPECT_TRUE(none.cancelled);
  EXPECT_TRUE(none.runs.empty());
  EXPECT_EQ(none.successRate, 0.0);
}

TEST(SeedBatchLibrary, RecordFolderHoldsOneReadableRecordingPerRun) {
  QTemporaryDir dir;
  SeedBatchOptions options = batchOptions(r2hScenarioFile(dir), 3, 2, 2);
  options.recordFolder = dir.filePath(QStringLiteral("recordings/batch"));  // created
  const SeedBatchResult result = runSeedBatch(options, curves());
  ASSERT_EQ(result.runs.size(), 2u);
  for (const RunResult& run : result.runs) {
    const QString expected =
        QDir(options.recordFolder)
            .filePath(QStringLiteral("run_%1.csv").arg(static_cast<qulonglong>(run.seed)));
    EXPECT_EQ(QString::fromStdString(run.recording), expected);
    ASSERT_TRUE(QFileInfo::exists(expected));
    const Recording recording = readRecording(expected);
    EXPECT_FALSE(recording.truncated);
    EXPECT_TRUE(recording.sidecar.summary.complete);
    EXPECT_EQ(recording.metadata().task, "r2h");
    EXPECT_EQ(recording.metadata().scenarioName, "short_r2h_A");
    EXPECT_EQ(recording.metadata().scenarioFile, options.scenarioFile.toStdString());
    EXPECT_NEAR(recording.records.back().time, run.simulatedTime, 0.003);
    EXPECT_GT(recording.records.size(), static_cast<std::size_t>(kDuration * 500 * 0.99));
    EXPECT_EQ(recording.transitions().size(), run.transitions.size());
  }
}

TEST(SeedBatchLibrary, ReportHasTheHeadlessKeysAndTheCommandsResultsForTheSameSeeds) {
  QTemporaryDir dir;
  const QString scenarioFile = r2hScenarioFile(dir);
  const QString reportPath = dir.filePath(QStringLiteral("headless.json"));
  const testing::CommandOutcome command =
      testing::runCommand(runHeadless,
                          {QStringLiteral("--headless"), QStringLiteral("--scenario"), scenarioFile,
                           QStringLiteral("--seeds"), QStringLiteral("2"), QStringLiteral("--seed"),
                           QStringLiteral("21"), QStringLiteral("--jobs"), QStringLiteral("2"),
                           QStringLiteral("--report"), reportPath},
                          kResources);
  ASSERT_EQ(command.status, 0) << command.err;
  QFile file(reportPath);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QJsonObject headless = QJsonDocument::fromJson(file.readAll()).object();

  const SeedBatchOptions options = batchOptions(scenarioFile, 21, 2, 2);
  const SeedBatchResult result = runSeedBatch(options, curves());
  QJsonObject parameterJson;
  const ParameterSchema parameters = schema();
  for (const ParameterSpec& spec : parameters.parameters()) {
    parameterJson[QString::fromStdString(spec.key)] =
        options.parameters.*(core::findParameterBinding(spec.key)->member);
  }
  const QJsonObject report = seedBatchReport(options, result, parameterJson);

  std::set<std::string> headlessKeys;
  std::set<std::string> reportKeys;
  keyPaths(headless, "", headlessKeys);
  keyPaths(report, "", reportKeys);
  EXPECT_EQ(reportKeys, headlessKeys);
  for (const char* key : {"software.name",
                          "software.version",
                          "scenario.name",
                          "scenario.file",
                          "scenario.task",
                          "scenario.object",
                          "scenario.duration_s",
                          "scenario.first_seed",
                          "scenario.seeds",
                          "scenario.receiver_timing_jitter_s",
                          "parameters",
                          "runs",
                          "runs[].scenario",
                          "runs[].seed",
                          "runs[].recording",
                          "runs[].success",
                          "runs[].failure",
                          "runs[].simulated_time_s",
                          "runs[].wall_time_s",
                          "runs[].phases",
                          "runs[].metrics",
                          "runs[].transitions",
                          "runs[].transitions_dropped",
                          "summary.runs",
                          "summary.successes",
                          "summary.success_rate",
                          "summary.success_rate_ci95",
                          "summary.cancelled",
                          "summary.failures",
                          "summary.metrics"}) {
    EXPECT_EQ(reportKeys.count(key), 1u) << key;
  }
  const QJsonObject summary = report[QStringLiteral("summary")].toObject();
  const QJsonArray interval = summary[QStringLiteral("success_rate_ci95")].toArray();
  ASSERT_EQ(interval.size(), 2);
  EXPECT_EQ(interval[0].toDouble(), result.successRateLow);
  EXPECT_EQ(interval[1].toDouble(), result.successRateHigh);
  EXPECT_FALSE(summary[QStringLiteral("cancelled")].toBool());
  EXPECT_EQ(report[QStringLiteral("parameters")], headless[QStringLiteral("parameters")]);
  EXPECT_EQ(report[QStringLiteral("scenario")], headless[QStringLiteral("scenario")]);

  // The same seeds give the same runs (the simulated world is seeded; wall times aside).
  const QJsonArray headlessRuns = headless[QStringLiteral("runs")].toArray();
  const QJsonArray reportRuns = report[QStringLiteral("runs")].toArray();
  ASSERT_EQ(reportRuns.size(), headlessRuns.size());
  for (int i = 0; i < reportRuns.size(); ++i) {
    QJsonObject a = reportRuns[i].toObject();
    QJsonObject b = headlessRuns[i].toObject();
    a.remove(QStringLiteral("wall_time_s"));
    b.remove(QStringLiteral("wall_time_s"));
    EXPECT_EQ(a, b) << "run " << i;
  }
  QJsonObject headlessSummary = headless[QStringLiteral("summary")].toObject();
  EXPECT_EQ(summary[QStringLiteral("successes")], headlessSummary[QStringLiteral("successes")]);
  EXPECT_EQ(summary[QStringLiteral("metrics")], headlessSummary[QStringLiteral("metrics")]);
  EXPECT_NE(command.out.find("2 runs, " + std::to_string(result.successes)), std::string::npos)
      << command.out;
}

}  // namespace
}  // namespace handover::app
