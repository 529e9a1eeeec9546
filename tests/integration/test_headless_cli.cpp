// The headless command (runHeadless, what `handover-studio --headless` runs): configuration
// errors exit 2 with a clear message and write nothing; a short real run writes a report with
// the documented keys; --fail-on-failure, --record (a recording that reads back), statistics.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <cmath>
#include <sstream>
#include <string>

#include "app/headless/headless_runner.hpp"
#include "app/recording/recording_reader.hpp"
#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR, HANDOVER_TARGET_DIR
#include "command_outcome.hpp"

namespace handover::app {
namespace {

const QString kResources = QString::fromUtf8(HANDOVER_RESOURCE_DIR);

using Outcome = testing::CommandOutcome;

Outcome run(const QStringList& arguments) {
  return testing::runCommand(runHeadless, QStringList{QStringLiteral("--headless")} + arguments,
                             kResources);
}

QString shippedScenario(const char* name) {
  return QDir(kResources).filePath(QStringLiteral("scenarios/") + QString::fromLatin1(name));
}

// A copy of the object A scenario as a plain H2R handover of `duration` seconds.
QString shortH2rScenario(const QTemporaryDir& dir, double duration) {
  QFile in(shippedScenario("h2r_r2h_object_A.json"));
  EXPECT_TRUE(in.open(QIODevice::ReadOnly));
  QJsonObject root = QJsonDocument::fromJson(in.readAll()).object();
  root[QStringLiteral("task")] = QStringLiteral("h2r");
  root[QStringLiteral("name")] = QStringLiteral("short_h2r_A");
  root[QStringLiteral("duration")] = duration;
  root.remove(QStringLiteral("human_receiver"));
  if (duration < 5.5) {  // the giver's scripted turn and move must fit the duration
    QJsonObject giver = root[QStringLiteral("human_giver")].toObject();
    giver.remove(QStringLiteral("rotation"));
    giver.remove(QStringLiteral("move"));
    root[QStringLiteral("human_giver")] = giver;
  }
  const QString path = dir.filePath(QStringLiteral("short_h2r.json"));
  QFile file(path);
  EXPECT_TRUE(file.open(QIODevice::WriteOnly));
  file.write(QJsonDocument(root).toJson());
  return path;
}

TEST(HeadlessCli, UnknownParameterExits2AndWritesNoReport) {
  QTemporaryDir dir;
  const QString report = dir.filePath(QStringLiteral("report.json"));
  const Outcome o = run({QStringLiteral("--scenario"), shippedScenario("h2r_r2h_object_A.json"),
                         QStringLiteral("--set"), QStringLiteral("fsm.no_such_key=1"),
                         QStringLiteral("--report"), report});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("unknown parameter \"fsm.no_such_key\""), std::string::npos) << o.err;
  EXPECT_FALSE(QFile::exists(report));
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files).size(), 0);  // no temporary file either
}

TEST(HeadlessCli, OutOfRangeValueExits2AndKeepsAnExistingReport) {
  QTemporaryDir dir;
  const QString report = dir.filePath(QStringLiteral("report.json"));
  {
    QFile previous(report);
    ASSERT_TRUE(previous.open(QIODevice::WriteOnly));
    previous.write("previous");
  }
  const Outcome o = run({QStringLiteral("--scenario"), shippedScenario("h2r_r2h_object_A.json"),
                         QStringLiteral("--set"), QStringLiteral("fsm.share_ratio=7"),
                         QStringLiteral("--report"), report});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("fsm.share_ratio"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("out of range"), std::string::npos) << o.err;
  QFile previous(report);
  ASSERT_TRUE(previous.open(QIODevice::ReadOnly));
  EXPECT_EQ(previous.readAll(), QByteArray("previous"));
}

TEST(HeadlessCli, UnreadableOrMalformedScenarioExits2) {
  QTemporaryDir dir;
  const QString report = dir.filePath(QStringLiteral("report.json"));
  const QString missing = dir.filePath(QStringLiteral("missing.json"));
  Outcome o = run({QStringLiteral("--scenario"), missing, QStringLiteral("--report"), report});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("missing.json"), std::string::npos) << o.err;
  EXPECT_FALSE(QFile::exists(report));

  const QString broken = dir.filePath(QStringLiteral("broken.json"));
  QFile file(broken);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  file.write("{ \"schema\": ");
  file.close();
  o = run({QStringLiteral("--scenario"), broken, QStringLiteral("--report"), report});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("broken.json"), std::string::npos) << o.err;
  EXPECT_FALSE(QFile::exists(report));
}

TEST(HeadlessCli, UsageErrorsExit2) {
  EXPECT_EQ(run({QStringLiteral("--seeds"), QStringLiteral("3")}).status, 2);  // no --scenario
  const QString a = shippedScenario("h2r_r2h_object_A.json");
  Outcome o = run({QStringLiteral("--scenario"), a, QStringLiteral("--bogus")});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("--bogus"), std::string::npos) << o.err;
  o = run({QStringLiteral("--scenario"), a, QStringLiteral("--seeds"), QStringLiteral("0")});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("--seeds"), std::string::npos) << o.err;
  o = run({QStringLiteral("--scenario"), a, QStringLiteral("--jobs"), QStringLiteral("9")});
  EXPECT_EQ(o.status, 2);
  o = run({QStringLiteral("--scenario"), a, QStringLiteral("--report")});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("--report"), std::string::npos) << o.err;
  o = run({QStringLiteral("--scenario"), a, QStringLiteral("--report"),
           QStringLiteral("/nonexistent-dir/x/report.json")});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("cannot write"), std::string::npos) << o.err;
}

// A report named like a recording's sidecar (run.json beside run.csv, or run_seed<S>.json of a
// batch) would overwrite it: refused before any run, naming both files; nothing is written.
TEST(HeadlessCli, AReportOverARecordingsSidecarIsRefused) {
  QTemporaryDir dir;
  const QString a = shippedScenario("h2r_r2h_object_A.json");
  const QString csv = dir.filePath(QStringLiteral("run.csv"));
  Outcome o = run({QStringLiteral("--scenario"), a, QStringLiteral("--record"), csv,
                   QStringLiteral("--report"), dir.filePath(QStringLiteral("run.json"))});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("is the file --record writes"), std::string::npos) << o.err;
  o = run({QStringLiteral("--scenario"), a, QStringLiteral("--seeds"), QStringLiteral("3"),
           QStringLiteral("--seed"), QStringLiteral("7"), QStringLiteral("--record"), csv,
           QStringLiteral("--report"), dir.filePath(QStringLiteral("run_seed9.json"))});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("run_seed9.json"), std::string::npos) << o.err;
  EXPECT_TRUE(QDir(dir.path()).entryList(QDir::Files).isEmpty());
}

TEST(HeadlessCli, ShortBatchWritesAReportWithTheDocumentedKeys) {
  QTemporaryDir dir;
  const QString scenario = shortH2rScenario(dir, 10.0);  // camera servo: grasp at ≈ 7.5 s
  const QString report = dir.filePath(QStringLiteral("report.json"));
  const Outcome o = run({QStringLiteral("--scenario"), scenario, QStringLiteral("--seeds"),
                         QStringLiteral("2"), QStringLiteral("--seed"), QStringLiteral("5"),
                         QStringLiteral("--set"), QStringLiteral("fsm.share_ratio=0.5"),
                         QStringLiteral("--report"), report, QStringLiteral("--fail-on-failure")});
  ASSERT_EQ(o.status, 0) << o.err << o.out;
  EXPECT_NE(o.err.find("run 1/2 seed 5: success"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("run 2/2 seed 6: success"), std::string::npos) << o.err;
  EXPECT_NE(o.out.find("2 runs, 2 successes"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("h2r.transfer_time_s"), std::string::npos) << o.out;

  QFile file(report);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  QJsonParseError error;
  const QJsonObject root = QJsonDocument::fromJson(file.readAll(), &error).object();
  ASSERT_EQ(error.error, QJsonParseError::NoError) << error.errorString().toStdString();

  const QJsonObject software = root[QStringLiteral("software")].toObject();
  EXPECT_EQ(software[QStringLiteral("name")].toString(), QStringLiteral("handover-studio"));
  EXPECT_FALSE(software[QStringLiteral("version")].toString().isEmpty());
  const QJsonObject s = root[QStringLiteral("scenario")].toObject();
  EXPECT_EQ(s[QStringLiteral("name")].toString(), QStringLiteral("short_h2r_A"));
  EXPECT_EQ(s[QStringLiteral("file")].toString(), scenario);
  EXPECT_EQ(s[QStringLiteral("task")].toString(), QStringLiteral("h2r"));
  EXPECT_EQ(s[QStringLiteral("object")].toString(), QStringLiteral("A"));
  const QJsonObject parameters = root[QStringLiteral("parameters")].toObject();
  EXPECT_DOUBLE_EQ(parameters[QStringLiteral("fsm.share_ratio")].toDouble(), 0.5);
  EXPECT_GT(parameters.size(), 10);

  const QJsonArray runs = root[QStringLiteral("runs")].toArray();
  ASSERT_EQ(runs.size(), 2);
  for (int i = 0; i < 2; ++i) {
    const QJsonObject r = runs[i].toObject();
    EXPECT_EQ(r[QStringLiteral("scenario")].toString(), QStringLiteral("short_h2r_A"));
    EXPECT_EQ(r[QStringLiteral("seed")].toInt(), 5 + i);
    EXPECT_TRUE(r[QStringLiteral("success")].isBool());
    EXPECT_TRUE(r[QStringLiteral("success")].toBool());
    EXPECT_TRUE(r[QStringLiteral("failure")].isNull());
    const QJsonObject m = r[QStringLiteral("metrics")].toObject();
    for (const char* key :
         {"h2r.success", "h2r.total_time_s", "h2r.transfer_time_s", "h2r.release_latency_s",
          "h2r.premature_releases", "h2r.receiver.peak_grip_force_N",
          "h2r.receiver.final_grip_force_N", "h2r.receiver.min_grip_margin",
          "h2r.receiver.peak_slip_angle_rad", "h2r.receiver.peak_slip_distance_m",
          "h2r.receiver.observer_rms_error_rad_s"}) {
      EXPECT_TRUE(m[QString::fromLatin1(key)].isDouble()) << key;
    }
    const double transfer = m[QStringLiteral("h2r.transfer_time_s")].toDouble();
    EXPECT_GT(transfer, 0.1);
    EXPECT_LT(transfer, 3.0);
    EXPECT_EQ(m[QStringLiteral("h2r.premature_releases")].toDouble(), 0.0);
    const QJsonArray transitions = r[QStringLiteral("transitions")].toArray();
    ASSERT_GE(transitions.size(), 3);  // Init → Grasp → MoveBack → Holding
    const QJsonObject t = transitions[1].toObject();
    for (const char* key : {"time", "robot", "machine", "from", "to", "guard"}) {
      EXPECT_TRUE(t.contains(QString::fromLatin1(key))) << key;
    }
    EXPECT_EQ(t[QStringLiteral("machine")].toString(), QStringLiteral("H2R"));
    EXPECT_EQ(t[QStringLiteral("to")].toString(), QStringLiteral("MoveBack"));
  }
  const QJsonObject summary = root[QStringLiteral("summary")].toObject();
  EXPECT_EQ(summary[QStringLiteral("runs")].toInt(), 2);
  EXPECT_EQ(summary[QStringLiteral("successes")].toInt(), 2);
  EXPECT_DOUBLE_EQ(summary[QStringLiteral("success_rate")].toDouble(), 1.0);
  EXPECT_TRUE(summary[QStringLiteral("failures")].toObject().isEmpty());
  const QJsonObject latency = summary[QStringLiteral("metrics")]
                                  .toObject()[QStringLiteral("h2r.release_latency_s")]
                                  .toObject();
  for (const char* key : {"mean", "std", "ci95", "min", "max", "n"}) {
    EXPECT_TRUE(latency[QString::fromLatin1(key)].isDouble()) << key;
  }
  EXPECT_EQ(latency[QStringLiteral("n")].toInt(), 2);
  EXPECT_LE(latency[QStringLiteral("min")].toDouble(), latency[QStringLiteral("mean")].toDouble());
}

TEST(HeadlessCli, FailOnFailureExits1) {
  QTemporaryDir dir;
  // 1 s ends before the robot has even grasped (≈ 7.5 s): a timeout. Every simulated second
  // here is 30 camera frames, twice.
  const QString scenario = shortH2rScenario(dir, 1.0);
  const QString report = dir.filePath(QStringLiteral("report.json"));
  Outcome o = run({QStringLiteral("--scenario"), scenario, QStringLiteral("--report"), report});
  EXPECT_EQ(o.status, 0) << o.err;  // it ran
  EXPECT_NE(o.err.find("failed: timeout"), std::string::npos) << o.err;
  EXPECT_NE(o.out.find("failures: timeout 1"), std::string::npos) << o.out;
  QFile file(report);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
  const QJsonObject r = root[QStringLiteral("runs")].toArray()[0].toObject();
  EXPECT_FALSE(r[QStringLiteral("success")].toBool());
  EXPECT_EQ(r[QStringLiteral("failure")].toString(), QStringLiteral("timeout"));
  EXPECT_TRUE(r[QStringLiteral("recording")].isNull());
  EXPECT_TRUE(r[QStringLiteral("metrics")]
                  .toObject()[QStringLiteral("h2r.transfer_time_s")]
                  .isNull());  // undefined figures are null
  EXPECT_EQ(root[QStringLiteral("summary")]
                .toObject()[QStringLiteral("failures")]
                .toObject()[QStringLiteral("timeout")]
                .toInt(),
            1);

  o = run({QStringLiteral("--scenario"), scenario, QStringLiteral("--fail-on-failure")});
  EXPECT_EQ(o.status, 1) << o.err;
}

TEST(HeadlessCli, RecordWritesOneReadableRecordingPerRun) {
  QTemporaryDir dir;
  const QString scenario = shortH2rScenario(dir, 1.5);  // a recording's content, not a handover
  const QString report = dir.filePath(QStringLiteral("report.json"));
  const QString record = dir.filePath(QStringLiteral("run.csv"));
  const Outcome o =
      run({QStringLiteral("--scenario"), scenario, QStringLiteral("--seeds"), QStringLiteral("2"),
           QStringLiteral("--record"), record, QStringLiteral("--report"), report});
  ASSERT_EQ(o.status, 0) << o.err;
  QFile file(report);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QJsonArray runs =
      QJsonDocument::fromJson(file.readAll()).object()[QStringLiteral("runs")].toArray();
  ASSERT_EQ(runs.size(), 2);
  for (int i = 0; i < 2; ++i) {
    const QJsonObject r = runs[i].toObject();
    const QString path = dir.filePath(QStringLiteral("run_seed%1.csv").arg(1 + i));
    EXPECT_EQ(r[QStringLiteral("recording")].toString(), path);
    const Recording recording = readRecording(path);
    EXPECT_FALSE(recording.truncated);
    EXPECT_EQ(recording.metadata().task, "h2r");
    EXPECT_EQ(recording.metadata().scenarioName, "short_h2r_A");
    EXPECT_GT(recording.records.size(), 700u);  // 500 Hz × 1.5 s
    EXPECT_EQ(static_cast<int>(recording.transitions().size()),
              r[QStringLiteral("transitions")].toArray().size());
  }

  const Outcome bad = run({QStringLiteral("--scenario"), scenario, QStringLiteral("--record"),
                           dir.filePath(QStringLiteral("no/such/folder/run.csv"))});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--record"), std::string::npos) << bad.err;
}

TEST(HeadlessCli, SummaryStatisticsOfKnownValues) {
  std::vector<RunResult> runs(4);
  const double values[] = {1.0, 2.0, 3.0, 4.0};
  for (int i = 0; i < 4; ++i) {
    runs[i].metrics = {{"a_s", values[i]}, {"b", i == 0 ? 7.0 : std::nan("")}};
  }
  const std::vector<MetricSummary> s = summarizeMetrics(runs);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].key, "a_s");
  EXPECT_EQ(s[0].n, 4);
  EXPECT_DOUBLE_EQ(s[0].mean, 2.5);
  EXPECT_NEAR(s[0].std, std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_NEAR(s[0].ci95, 3.182 * std::sqrt(5.0 / 3.0) / 2.0, 1e-9);  // t(0.975, 3)
  EXPECT_DOUBLE_EQ(s[0].min, 1.0);
  EXPECT_DOUBLE_EQ(s[0].max, 4.0);
  EXPECT_EQ(s[1].n, 1);  // NaN (undefined) runs are left out
  EXPECT_DOUBLE_EQ(s[1].mean, 7.0);
  EXPECT_DOUBLE_EQ(s[1].std, 0.0);
  EXPECT_TRUE(std::isnan(s[1].ci95));
}

}  // namespace
}  // namespace handover::app
