// Studies run on the simulated world (app/study): a two-point grid of short R2H runs in one
// process and in three shards; each point is the seed batch of its parameters, the merged shards
// are the one-process report, merges of the wrong shards are refused, a stop keeps a valid
// partial report, the CSV has the report's figures, and the commands' usage errors write nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <atomic>
#include <memory>

#include "app/config/parameter_schema.hpp"
#include "app/headless/seed_batch.hpp"
#include "app/study/study_command.hpp"
#include "app/study/study_report.hpp"
#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR
#include "command_outcome.hpp"
#include "scenario_files.hpp"
#include "study_process_support.hpp"

namespace handover::app {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const QString kResources = QString::fromUtf8(HANDOVER_RESOURCE_DIR);

std::shared_ptr<const core::LimitSurfaceCurves> curves() {
  static const auto shared = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  return shared;
}

class Study : public ::testing::Test {
 protected:
  // The R2H from holding, 13 s (the robot releases at 12.0–12.7 s); point 0 arms Eq. 16 after
  // 0.5 s in Sharing (the default: every handover succeeds), point 1 after 3 s (longer than the
  // partner shares before it pulls: no release).
  static void SetUpTestSuite() {
    folder_ = new QTemporaryDir;
    testing::writeR2hFromHoldingScenario(folder_->path(), 13.0);
    const QJsonObject study{
        {QStringLiteral("study"), QStringLiteral("arm time")},
        {QStringLiteral("scenarios"), QJsonArray{QStringLiteral("short_r2h.json")}},
        {QStringLiteral("seeds"), 2},
        {QStringLiteral("first_seed"), 5},
        {QStringLiteral("grid"),
         QJsonObject{{QStringLiteral("fsm.release_arm_time"), QJsonArray{0.5, 3.0}}}}};
    studyFile_ = new QString(folder_->filePath(QStringLiteral("study.json")));
    QFile file(*studyFile_);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(QJsonDocument(study).toJson());
    file.close();
    spec_ = new StudySpec(loadStudy(*studyFile_, kResources));
    whole_ = new QJsonObject(studyReport(*spec_, runStudy(*spec_, {1, 1}, 2, curves())));
    for (int i = 1; i <= 3; ++i) {
      shards_[i - 1] = new QJsonObject(studyReport(*spec_, runStudy(*spec_, {i, 3}, 1, curves())));
    }
  }
  static void TearDownTestSuite() {
    for (QJsonObject*& shard : shards_) {
      delete shard;
      shard = nullptr;
    }
    delete whole_;
    delete spec_;
    delete studyFile_;
    delete folder_;
  }
  static QJsonObject point(const QJsonObject& report, int index) {
    return report.value(QStringLiteral("points")).toArray()[index].toObject();
  }
  static std::vector<QJsonObject> shards() { return {*shards_[0], *shards_[1], *shards_[2]}; }
  static QStringList shardNames() {
    return {QStringLiteral("s1.json"), QStringLiteral("s2.json"), QStringLiteral("s3.json")};
  }
  static std::string mergeError(const std::vector<QJsonObject>& reports) {
    try {
      mergeStudyReports(
          reports, {QStringLiteral("a.json"), QStringLiteral("b.json"), QStringLiteral("c.json")});
    } catch (const StudyMergeError& e) {
      return e.what();
    }
    ADD_FAILURE() << "the merge was accepted";
    return {};
  }

  static QTemporaryDir* folder_;
  static QString* studyFile_;
  static StudySpec* spec_;
  static QJsonObject* whole_;
  static QJsonObject* shards_[3];
};
QTemporaryDir* Study::folder_ = nullptr;
QString* Study::studyFile_ = nullptr;
StudySpec* Study::spec_ = nullptr;
QJsonObject* Study::whole_ = nullptr;
QJsonObject* Study::shards_[3] = {};

TEST_F(Study, EachPointIsTheSeedBatchOfItsParameters) {
  const QJsonObject& report = *whole_;
  EXPECT_TRUE(report.value(QStringLiteral("complete")).toBool());
  EXPECT_FALSE(report.value(QStringLiteral("cancelled")).toBool());
  EXPECT_EQ(report.value(QStringLiteral("runs")).toArray().size(), 4);
  EXPECT_EQ(point(report, 0).value(QStringLiteral("successes")).toInt(), 2);
  EXPECT_EQ(point(report, 1).value(QStringLiteral("successes")).toInt(), 0);
  EXPECT_EQ(point(report, 1)
                .value(QStringLiteral("failures"))
                .toObject()
                .value(QStringLiteral("timeout")),
            2);
  EXPECT_EQ(point(report, 1)
                .value(QStringLiteral("values"))
                .toObject()
                .value(QStringLiteral("fsm.release_arm_time")),
            3.0);
  // Point 1 = the headless batch of its parameters (seeds 5 and 6, the same partner timing).
  const ParameterSchema schema =
      ParameterSchema::load(QDir(kResources).filePath(QStringLiteral("parameters.json")));
  SeedBatchOptions batch;
  batch.scenario = spec_->scenarios[0].spec;
  batch.parameters = schema.defaults();
  schema.applyAssignments(batch.parameters, {"fsm.release_arm_time=3"}, QStringLiteral("test"));
  batch.firstSeed = 5;
  batch.seeds = 2;
  const SeedBatchResult seeds = runSeedBatch(batch, curves());
  const QJsonObject batchSummary =
      seedBatchReport(batch, seeds, {}).value(QStringLiteral("summary")).toObject();
  EXPECT_EQ(point(report, 1).value(QStringLiteral("metrics")),
            batchSummary.value(QStringLiteral("metrics")));
  EXPECT_EQ(point(report, 1).value(QStringLiteral("success_rate_ci95")),
            batchSummary.value(QStringLiteral("success_rate_ci95")));
  // The summary of the whole study: 2 of 4, with the Wilson interval of 2/4.
  const QJsonObject summary = report.value(QStringLiteral("summary")).toObject();
  EXPECT_EQ(summary.value(QStringLiteral("successes")).toInt(), 2);
  EXPECT_EQ(summary.value(QStringLiteral("expected_runs")).toInt(), 4);
  EXPECT_NEAR(summary.value(QStringLiteral("success_rate_ci95")).toArray()[0].toDouble(),
              wilsonLow(2, 4), 1e-12);
  // Each point's latency has its 95 % interval (n = 2: Student t with 1 degree of freedom).
  const QJsonObject latency = point(report, 0)
                                  .value(QStringLiteral("metrics"))
                                  .toObject()
                                  .value(QStringLiteral("r2h.release_latency_s"))
                                  .toObject();
  EXPECT_EQ(latency.value(QStringLiteral("n")).toInt(), 2);
  EXPECT_GT(latency.value(QStringLiteral("mean")).toDouble(), 0.2);
  EXPECT_LT(latency.value(QStringLiteral("mean")).toDouble(), 1.5);
  EXPECT_TRUE(latency.value(QStringLiteral("ci95")).isDouble());
}

TEST_F(Study, ShardsMergeIntoTheOneProcessReport) {
  int held = 0;
  for (int i = 0; i < 3; ++i) {
    const QJsonObject& shard = *shards_[i];
    EXPECT_EQ(shard.value(QStringLiteral("shard")).toObject().value(QStringLiteral("index")),
              i + 1);
    EXPECT_TRUE(shard.value(QStringLiteral("complete")).toBool());
    for (const QJsonValue& run : shard.value(QStringLiteral("runs")).toArray()) {
      EXPECT_EQ(run.toObject().value(QStringLiteral("run")).toInt() % 3, i);
      ++held;
    }
  }
  EXPECT_EQ(held, 4);
  int missing = -1;
  // In any order of the files.
  const QJsonObject merged =
      mergeStudyReports({*shards_[2], *shards_[0], *shards_[1]}, shardNames(), &missing);
  EXPECT_EQ(missing, 0);
  EXPECT_TRUE(merged.value(QStringLiteral("complete")).toBool());
  EXPECT_EQ(merged.value(QStringLiteral("summary")), whole_->value(QStringLiteral("summary")));
  EXPECT_EQ(merged.value(QStringLiteral("points")), whole_->value(QStringLiteral("points")));
  EXPECT_EQ(merged.value(QStringLiteral("study")), whole_->value(QStringLiteral("study")));
  EXPECT_EQ(testing::runsWithoutWallTime(merged), testing::runsWithoutWallTime(*whole_));
  EXPECT_EQ(merged.value(QStringLiteral("merged_from")).toArray().size(), 3);
  // Through the files, as --merge reads them.
  const QString out = folder_->filePath(QStringLiteral("merged.json"));
  QStringList arguments{QStringLiteral("--merge"), out};
  for (int i = 0; i < 3; ++i) {
    const QString path = folder_->filePath(shardNames()[i]);
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(QJsonDocument(*shards_[i]).toJson());
    arguments << path;
  }
  const testing::CommandOutcome o =
      testing::runCommand([](const QStringList& a, const QString&, std::ostream& so,
                             std::ostream& se) { return runMergeCommand(a, so, se); },
                          arguments, kResources);
  ASSERT_EQ(o.status, 0) << o.err;
  const QJsonObject fromFiles = readJsonObjectFile(out);
  EXPECT_EQ(fromFiles.value(QStringLiteral("points")), whole_->value(QStringLiteral("points")));
  EXPECT_EQ(fromFiles.value(QStringLiteral("summary")), whole_->value(QStringLiteral("summary")));
}

TEST_F(Study, AMergeRefusesAnotherStudyAnotherVersionARunHeldTwiceAndNotAReport) {
  EXPECT_THAT(mergeError({*shards_[0], *shards_[1], *shards_[0]}),
              AllOf(HasSubstr("c.json"), HasSubstr("is also in a.json")));
  QJsonObject other = *shards_[2];
  QJsonObject study = other.value(QStringLiteral("study")).toObject();
  study[QStringLiteral("fingerprint")] = QStringLiteral("0123456789abcdef");
  other[QStringLiteral("study")] = study;
  EXPECT_THAT(mergeError({*shards_[0], *shards_[1], other}),
              AllOf(HasSubstr("c.json"), HasSubstr("another study")));
  QJsonObject older = *shards_[1];
  older[QStringLiteral("software")] =
      QJsonObject{{QStringLiteral("version"), QStringLiteral("0.0.1")}};
  EXPECT_THAT(mergeError({*shards_[0], older, *shards_[2]}),
              AllOf(HasSubstr("b.json"), HasSubstr("written by handover-studio 0.0.1")));
  EXPECT_THAT(mergeError({*shards_[0], seedBatchReport({}, {}, {})}),
              AllOf(HasSubstr("b.json"), HasSubstr("not a study report")));
  // A shard missing: merged, but not complete.
  int missing = -1;
  const QJsonObject partial = mergeStudyReports({*shards_[0], *shards_[2]}, shardNames(), &missing);
  EXPECT_EQ(missing, 1);
  EXPECT_FALSE(partial.value(QStringLiteral("complete")).toBool());
  EXPECT_EQ(partial.value(QStringLiteral("summary")).toObject().value(QStringLiteral("runs")), 3);
}

TEST_F(Study, AStopKeepsTheFinishedRunsInAValidReport) {
  std::atomic<bool> stop{false};
  const StudyResult result = runStudy(
      *spec_, {1, 1}, 1, curves(), [&](const StudyProgress&) { stop = true; }, &stop);
  ASSERT_EQ(result.runs.size(), 1u);  // no run started after the stop
  const QJsonObject report = studyReport(*spec_, result);
  EXPECT_FALSE(report.value(QStringLiteral("complete")).toBool());
  EXPECT_TRUE(report.value(QStringLiteral("cancelled")).toBool());
  EXPECT_EQ(report.value(QStringLiteral("summary")).toObject().value(QStringLiteral("runs")), 1);
  EXPECT_EQ(point(report, 0).value(QStringLiteral("runs")), 1);
  // The finished run is the study's run 0 with the figures of the whole study's.
  EXPECT_EQ(testing::runsWithoutWallTime(report)[0], testing::runsWithoutWallTime(*whole_)[0]);
  EXPECT_TRUE(point(report, 1).value(QStringLiteral("success_rate")).isNull());  // no run
  // Abandoned before the first tick: nothing is reported.
  const std::atomic<bool> abandon{true};
  const StudyResult none = runStudy(*spec_, {1, 1}, 2, curves(), {}, nullptr, &abandon);
  EXPECT_TRUE(none.runs.empty());
  EXPECT_TRUE(none.cancelled);
  const RunResult cut = runScenarioOnce(spec_->scenarios[0].spec, spec_->points[0].parameters,
                                        curves(), nullptr, &abandon);
  EXPECT_TRUE(cut.abandoned);
  EXPECT_EQ(cut.simulatedTime, 0.0);
}

TEST_F(Study, TheCsvHasARowPerPointWithItsValuesAndFigures) {
  const QList<QByteArray> lines = studyCsv(*whole_).trimmed().split('\n');
  ASSERT_EQ(lines.size(), 3);
  const QList<QByteArray> header = lines[0].split(',');
  const auto column = [&](const char* name) {
    const int at = static_cast<int>(header.indexOf(QByteArray(name)));
    EXPECT_GE(at, 0) << name;
    return at;
  };
  const int value = column("fsm.release_arm_time");
  const int rate = column("success_rate");
  const int latency = column("r2h.release_latency_s.mean");
  const int timeouts = column("failures_timeout");
  for (int p = 0; p < 2; ++p) {
    const QList<QByteArray> row = lines[p + 1].split(',');
    ASSERT_EQ(row.size(), header.size());
    const QJsonObject entry = point(*whole_, p);
    EXPECT_EQ(row[0].toInt(), p);
    EXPECT_EQ(row[value].toDouble(), p == 0 ? 0.5 : 3.0);
    EXPECT_EQ(row[rate].toDouble(), entry.value(QStringLiteral("success_rate")).toDouble());
    EXPECT_EQ(row[timeouts].toInt(), p == 0 ? 0 : 2);
    const QJsonValue mean = entry.value(QStringLiteral("metrics"))
                                .toObject()
                                .value(QStringLiteral("r2h.release_latency_s"))
                                .toObject()
                                .value(QStringLiteral("mean"));
    if (mean.isDouble()) {
      EXPECT_EQ(row[latency].toDouble(), mean.toDouble());  // full precision
    } else {
      EXPECT_TRUE(row[latency].isEmpty());  // no release: not defined
    }
  }
}

TEST_F(Study, UsageErrorsExit2AndWriteNothing) {
  const auto study = [](const QStringList& arguments) {
    return testing::runCommand([](const QStringList& a, const QString& r, std::ostream& so,
                                  std::ostream& se) { return runStudyCommand(a, r, so, se); },
                               QStringList{QStringLiteral("--study")} + arguments, kResources);
  };
  const QString report = folder_->filePath(QStringLiteral("never.json"));
  const QStringList write{QStringLiteral("--report"), report};
  EXPECT_THAT(
      study(QStringList{*studyFile_, QStringLiteral("--shard"), QStringLiteral("4/3")} + write).err,
      HasSubstr("--shard \"4/3\""));
  EXPECT_THAT(
      study(QStringList{*studyFile_, QStringLiteral("--jobs"), QStringLiteral("0")} + write).err,
      HasSubstr("--jobs"));
  EXPECT_THAT(study(QStringList{*studyFile_, QStringLiteral("--frobnicate")} + write).err,
              HasSubstr("unknown argument \"--frobnicate\""));
  EXPECT_THAT(study(QStringList{folder_->filePath(QStringLiteral("none.json"))} + write).err,
              HasSubstr("none.json: cannot be read"));
  const testing::CommandOutcome check =
      study(QStringList{*studyFile_, QStringLiteral("--check")} + write);
  EXPECT_EQ(check.status, 0);
  EXPECT_THAT(check.err, HasSubstr("2 points × 2 seeds = 4 runs: the study is valid"));
  EXPECT_EQ(
      study(QStringList{*studyFile_, QStringLiteral("--shard"), QStringLiteral("0/2")} + write)
          .status,
      2);
  EXPECT_FALSE(QFile::exists(report));
  const auto merge = [](const QStringList& arguments) {
    return testing::runCommand([](const QStringList& a, const QString&, std::ostream& so,
                                  std::ostream& se) { return runMergeCommand(a, so, se); },
                               QStringList{QStringLiteral("--merge")} + arguments, kResources);
  };
  const testing::CommandOutcome unreadable =
      merge({report, folder_->filePath(QStringLiteral("no_shard.json"))});
  EXPECT_EQ(unreadable.status, 2);
  EXPECT_THAT(unreadable.err, HasSubstr("no_shard.json: cannot be read"));
  EXPECT_EQ(merge({report}).status, 2);  // no shard
  EXPECT_FALSE(QFile::exists(report));
}

}  // namespace
}  // namespace handover::app
