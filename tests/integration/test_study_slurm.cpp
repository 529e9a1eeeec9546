// A study on a real Slurm cluster: a private one-node cluster (slurm/one_node_cluster.sh: munged,
// slurmctld, slurmd of Debian's slurm-wlm, started by the test and stopped after it), the study
// submitted by scripts/study-slurm as a job array of three shards and a dependent merge job, the
// merged report equal to the same study run in this process.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <memory>

#include "app/config/json_fields.hpp"
#include "app/study/study_report.hpp"
#include "build_paths.hpp"  // HANDOVER_SOURCE_DIR, HANDOVER_STUDIO_BINARY
#include "study_process_support.hpp"

namespace handover::app {
namespace {

constexpr int kSafetyMs = 900000;  // a safety net: sbatch --wait returns when the merge has ended

const QString kSource = QString::fromUtf8(HANDOVER_SOURCE_DIR);

struct Finished {
  int exitCode = -1;
  QByteArray out;
  QByteArray err;
};

Finished runProgram(const QString& program, const QStringList& arguments,
                    const QProcessEnvironment& environment) {
  QProcess process;
  process.setProcessEnvironment(environment);
  process.start(program, arguments);
  Finished finished;
  if (!process.waitForStarted() || !process.waitForFinished(kSafetyMs)) {
    finished.err = "did not run to its end: " + process.errorString().toUtf8();
    process.kill();
    process.waitForFinished();
  }
  finished.out += process.readAllStandardOutput();
  finished.err += process.readAllStandardError();
  finished.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
  return finished;
}

class StudySlurm : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::ensureCoreApplication();
    ASSERT_TRUE(folder_.isValid());
    clusterDir_ = folder_.filePath(QStringLiteral("cluster"));
    const Finished started =
        runProgram(QStringLiteral("bash"),
                   {kSource + QStringLiteral("/tests/integration/slurm/one_node_cluster.sh"),
                    QStringLiteral("start"), clusterDir_},
                   QProcessEnvironment::systemEnvironment());
    started_ = true;
    ASSERT_EQ(started.exitCode, 0) << started.err.toStdString();
    environment_ = QProcessEnvironment::systemEnvironment();
    environment_.insert(QStringLiteral("SLURM_CONF"), QString::fromUtf8(started.out.trimmed()));
  }
  void TearDown() override {
    if (!started_) return;
    const Finished stopped =
        runProgram(QStringLiteral("bash"),
                   {kSource + QStringLiteral("/tests/integration/slurm/one_node_cluster.sh"),
                    QStringLiteral("stop"), clusterDir_},
                   QProcessEnvironment::systemEnvironment());
    EXPECT_EQ(stopped.exitCode, 0) << stopped.err.toStdString();
  }

  QTemporaryDir folder_;
  QString clusterDir_;
  bool started_ = false;
  QProcessEnvironment environment_;
};

TEST_F(StudySlurm, AJobArrayOfShardsAndItsMergeGiveTheOneProcessStudy) {
  // 2 points × 3 seeds of 2 s runs (the handovers themselves are test_study's; here what counts
  // is that Slurm ran every shard and that the merge is the one-process study).
  const QString study = testing::writeArmTimeStudy(folder_.path(), 3, 2.0);
  const QString out = folder_.filePath(QStringLiteral("out"));
  const Finished submitted =
      runProgram(QStringLiteral("bash"),
                 {kSource + QStringLiteral("/scripts/study-slurm"), study, QStringLiteral("3"),
                  QStringLiteral("--out"), out, QStringLiteral("--binary"),
                  QString::fromUtf8(HANDOVER_STUDIO_BINARY), QStringLiteral("--wait")},
                 environment_);
  const auto logs = [&] {
    QString text;
    for (const QString& name : QDir(out + QStringLiteral("/logs")).entryList(QDir::Files)) {
      QFile log(out + QStringLiteral("/logs/") + name);
      if (log.open(QIODevice::ReadOnly)) text += name + QStringLiteral(":\n") + log.readAll();
    }
    return text.toStdString();
  };
  ASSERT_EQ(submitted.exitCode, 0)
      << submitted.out.toStdString() << submitted.err.toStdString() << logs();
  EXPECT_THAT(submitted.out.toStdString(), ::testing::HasSubstr("job array"));

  // Every shard ran as a task of the array (its own report, its slice of the runs).
  for (int i = 1; i <= 3; ++i) {
    const QJsonObject shard = readJsonObjectFile(out + QStringLiteral("/shard-%1.json").arg(i));
    EXPECT_EQ(shard.value(QStringLiteral("shard")).toObject().value(QStringLiteral("index")), i);
    EXPECT_TRUE(shard.value(QStringLiteral("complete")).toBool()) << logs();
  }
  const QJsonObject merged = readJsonObjectFile(out + QStringLiteral("/report.json"));
  EXPECT_TRUE(merged.value(QStringLiteral("complete")).toBool());
  EXPECT_EQ(merged.value(QStringLiteral("merged_from")).toArray().size(), 3);
  EXPECT_TRUE(QFile::exists(out + QStringLiteral("/report.csv")));

  // The same study in this process.
  const StudySpec spec = loadStudy(study, QString::fromUtf8(HANDOVER_RESOURCE_DIR));
  const QJsonObject whole = studyReport(
      spec, runStudy(spec, {1, 1}, 2, std::make_shared<const core::LimitSurfaceCurves>(4.0)));
  EXPECT_EQ(merged.value(QStringLiteral("summary")), whole.value(QStringLiteral("summary")));
  EXPECT_EQ(merged.value(QStringLiteral("points")), whole.value(QStringLiteral("points")));
  EXPECT_EQ(merged.value(QStringLiteral("study")), whole.value(QStringLiteral("study")));
  EXPECT_EQ(testing::runsWithoutWallTime(merged), testing::runsWithoutWallTime(whole));
  EXPECT_EQ(merged.value(QStringLiteral("runs")).toArray().size(), 6);
}

}  // namespace
}  // namespace handover::app
