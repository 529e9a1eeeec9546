// The replay command (runReplayCommand, what `handover-studio --replay` runs) on a real recorded
// simulated run: the recorded parameters reproduce every transition, a changed threshold moves
// them and the JSON report says so, and bad input exits 2 with a message and writes no report.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <memory>
#include <sstream>
#include <string>

#include "app/headless/headless_runner.hpp"
#include "app/headless/replay_command.hpp"
#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR, HANDOVER_TARGET_DIR
#include "command_outcome.hpp"

namespace handover::app {
namespace {

const QString kResources = QString::fromUtf8(HANDOVER_RESOURCE_DIR);

using Outcome = testing::CommandOutcome;

Outcome replay(const QStringList& arguments) {
  return testing::runCommand(runReplayCommand, arguments, kResources);
}

QJsonObject readJson(const QString& path) {
  QFile file(path);
  EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
  return QJsonDocument::fromJson(file.readAll()).object();
}

// One recording for the whole suite: the shipped H2R → R2H handover of object A, cut to 30 s
// (the R2H release is at about 25.5 s).
class ReplayCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<QTemporaryDir>();
    ASSERT_TRUE(dir_->isValid());
    QFile in(QDir(kResources).filePath(QStringLiteral("scenarios/h2r_r2h_object_A.json")));
    ASSERT_TRUE(in.open(QIODevice::ReadOnly));
    QJsonObject root = QJsonDocument::fromJson(in.readAll()).object();
    root[QStringLiteral("duration")] = 30.0;
    const QString scenario = dir_->filePath(QStringLiteral("h2r_r2h_A_30s.json"));
    QFile outFile(scenario);
    ASSERT_TRUE(outFile.open(QIODevice::WriteOnly));
    outFile.write(QJsonDocument(root).toJson());
    outFile.close();
    csv_ = dir_->filePath(QStringLiteral("run.csv"));
    std::ostringstream out;
    std::ostringstream err;
    const int status = runHeadless({QStringLiteral("--headless"), QStringLiteral("--scenario"),
                                    scenario, QStringLiteral("--record"), csv_},
                                   kResources, out, err);
    ASSERT_EQ(status, 0) << err.str();
    ASSERT_TRUE(QFile::exists(csv_)) << out.str() << err.str();
  }
  static void TearDownTestSuite() { dir_.reset(); }

  static QString path(const char* name) { return dir_->filePath(QString::fromLatin1(name)); }

  static std::unique_ptr<QTemporaryDir> dir_;
  static QString csv_;
};

std::unique_ptr<QTemporaryDir> ReplayCommand::dir_;
QString ReplayCommand::csv_;

TEST_F(ReplayCommand, RecordedParametersReproduceEveryTransition) {
  const QString report = path("same.json");
  const Outcome o = replay({QStringLiteral("--replay"), csv_, QStringLiteral("--report"), report});
  ASSERT_EQ(o.status, 0) << o.err;
  const QJsonObject json = readJson(report);
  EXPECT_EQ(json[QStringLiteral("schema")].toString(),
            QStringLiteral("handover-studio/replay-report"));
  EXPECT_EQ(json[QStringLiteral("moved")].toInt(), 0);
  EXPECT_EQ(json[QStringLiteral("appeared")].toInt(), 0);
  EXPECT_EQ(json[QStringLiteral("disappeared")].toInt(), 0);
  EXPECT_TRUE(json[QStringLiteral("parameter_changes")].toArray().isEmpty());
  const QJsonArray transitions = json[QStringLiteral("transitions")].toArray();
  // H2R: Init→Grasp→MoveBack→Holding; R2H: Init→Wait→Sharing→Wait→Sharing→Release→End.
  ASSERT_EQ(transitions.size(), 9) << o.out;
  for (const QJsonValue& t : transitions) {
    EXPECT_EQ(t[QStringLiteral("status")].toString(), QStringLiteral("same"));
    EXPECT_DOUBLE_EQ(t[QStringLiteral("shift")].toDouble(), 0.0);
  }
  EXPECT_NE(o.out.find("0 moved, 0 appeared, 0 disappeared"), std::string::npos) << o.out;
}

TEST_F(ReplayCommand, LowerSharingRatioMovesTheR2hTransitions) {
  // ν_s = 0.45 with ψ_z = 0.3: sharing is entered later (Eq. 14 needs more of the weight taken:
  // 55 % of it, the partner takes 60 %), and the lift releases earlier (Eq. 16). (With ν_s = 0.3
  // the 60 % share never enters Sharing, the lift does, and Eq. 16 then waits for T_arm.)
  const QString report = path("changed.json");
  const Outcome o =
      replay({QStringLiteral("--replay"), csv_, QStringLiteral("--set"),
              QStringLiteral("fsm.share_ratio=0.45"), QStringLiteral("--set"),
              QStringLiteral("fsm.lift_threshold=0.3"), QStringLiteral("--report"), report});
  ASSERT_EQ(o.status, 0) << o.err;
  const QJsonObject json = readJson(report);
  EXPECT_GT(json[QStringLiteral("moved")].toInt(), 0) << o.out;
  const QJsonArray changes = json[QStringLiteral("parameter_changes")].toArray();
  ASSERT_EQ(changes.size(), 2);
  bool sawShareRatio = false;
  for (const QJsonValue& c : changes) {
    if (c[QStringLiteral("key")].toString() == QStringLiteral("fsm.share_ratio")) {
      sawShareRatio = true;
      EXPECT_DOUBLE_EQ(c[QStringLiteral("recorded")].toDouble(), 0.5);
      EXPECT_DOUBLE_EQ(c[QStringLiteral("replayed")].toDouble(), 0.45);
    }
  }
  EXPECT_TRUE(sawShareRatio);
  bool releaseMoved = false;
  for (const QJsonValue& t : json[QStringLiteral("transitions")].toArray()) {
    if (t[QStringLiteral("machine")].toString() == QStringLiteral("R2H") &&
        t[QStringLiteral("to")].toString() == QStringLiteral("Release")) {
      EXPECT_EQ(t[QStringLiteral("status")].toString(), QStringLiteral("moved"));
      EXPECT_LT(t[QStringLiteral("shift")].toDouble(), 0.0) << "a lower ψ_z releases earlier";
      releaseMoved = true;
    }
    // The H2R part does not read ν_s or ψ_z.
    if (t[QStringLiteral("machine")].toString() == QStringLiteral("H2R")) {
      EXPECT_EQ(t[QStringLiteral("status")].toString(), QStringLiteral("same"));
    }
  }
  EXPECT_TRUE(releaseMoved);
}

TEST_F(ReplayCommand, MotionKeysReachTheStateMachines) {
  // motion.contact_confirm_time 0.03 → 0.01 s: the H2R grasp contact counts 0.02 s earlier.
  // (A longer confirmation cannot be judged open loop: the recorded servo stops when the
  // recorded machine left Grasp, and the replayed machine then sees "object lost".)
  const QString report = path("motion.json");
  const Outcome o = replay({QStringLiteral("--replay"), csv_, QStringLiteral("--set"),
                            QStringLiteral("motion.contact_confirm_time=0.01"),
                            QStringLiteral("--report"), report});
  ASSERT_EQ(o.status, 0) << o.err;
  bool found = false;
  for (const QJsonValue& t : readJson(report)[QStringLiteral("transitions")].toArray()) {
    if (t[QStringLiteral("machine")].toString() == QStringLiteral("H2R") &&
        t[QStringLiteral("to")].toString() == QStringLiteral("MoveBack")) {
      found = true;
      EXPECT_EQ(t[QStringLiteral("status")].toString(), QStringLiteral("moved")) << o.out;
      EXPECT_NEAR(t[QStringLiteral("shift")].toDouble(), -0.02, 0.007) << o.out;
    }
  }
  EXPECT_TRUE(found) << o.out;
}

TEST_F(ReplayCommand, BadInputExitsTwoAndWritesNoReport) {
  const QString report = path("never.json");
  Outcome o =
      replay({QStringLiteral("--replay"), path("missing.csv"), QStringLiteral("--report"), report});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("missing.csv"), std::string::npos) << o.err;

  o = replay({QStringLiteral("--replay"), csv_, QStringLiteral("--set"),
              QStringLiteral("fsm.lift_threshold=99"), QStringLiteral("--report"), report});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("fsm.lift_threshold"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("allowed"), std::string::npos) << o.err;

  o = replay({QStringLiteral("--replay"), csv_, QStringLiteral("--set"),
              QStringLiteral("fsm.no_such_key=1")});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("no_such_key"), std::string::npos) << o.err;

  o = replay({QStringLiteral("--replay"), csv_, QStringLiteral("--bogus")});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("--bogus"), std::string::npos) << o.err;

  o = replay({QStringLiteral("--replay")});
  EXPECT_EQ(o.status, 2);

  // A corrupt sidecar: the recording is named and nothing is replayed.
  const QString corruptCsv = path("corrupt.csv");
  ASSERT_TRUE(QFile::copy(csv_, corruptCsv));
  QFile sidecar(path("corrupt.json"));
  ASSERT_TRUE(sidecar.open(QIODevice::WriteOnly));
  sidecar.write("{ \"schema\": \"handover-studio/recording\", ");
  sidecar.close();
  o = replay({QStringLiteral("--replay"), corruptCsv, QStringLiteral("--report"), report});
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("corrupt.json"), std::string::npos) << o.err;

  EXPECT_FALSE(QFile::exists(report)) << "no report after an error";
}

TEST_F(ReplayCommand, TruncatedRecordingReplaysUpToItsLastCompleteRow) {
  // A crash leaves a CSV cut mid-row: the replay runs on what was flushed and says so.
  QFile full(csv_);
  ASSERT_TRUE(full.open(QIODevice::ReadOnly));
  const QByteArray bytes = full.readAll();
  const QString cutCsv = path("cut.csv");
  QFile cut(cutCsv);
  ASSERT_TRUE(cut.open(QIODevice::WriteOnly));
  cut.write(bytes.left(bytes.size() * 2 / 3 + 7));  // ~20 s of 30, mid-line
  cut.close();
  ASSERT_TRUE(QFile::copy(QString(csv_).replace(QStringLiteral(".csv"), QStringLiteral(".json")),
                          path("cut.json")));
  const Outcome o = replay({QStringLiteral("--replay"), cutCsv});
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.out.find("cut off"), std::string::npos) << o.out;
  // The H2R part (before 10 s) is all there and the same.
  EXPECT_NE(o.out.find("Init -> Grasp"), std::string::npos);
  EXPECT_NE(o.out.find("disappeared"), std::string::npos) << "the R2H release is past the cut";
}

}  // namespace
}  // namespace handover::app
