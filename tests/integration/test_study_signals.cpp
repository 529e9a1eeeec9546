// `handover-studio --study` as a process stopped by a signal: Ctrl-C lets the run in progress
// finish and writes a valid partial report; a second SIGTERM abandons the run in progress. The
// test waits for the program's own output (a finished run, the stop message), never for time.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <csignal>

#include "app/config/json_fields.hpp"
#include "build_paths.hpp"  // HANDOVER_STUDIO_BINARY
#include "study_process_support.hpp"

namespace handover::app {
namespace {

using ::testing::HasSubstr;

constexpr int kSafetyMs = 600000;  // a safety net only: every wait ends on the program's output
constexpr int kSeeds = 100;        // 200 runs: far more than finish before the signal lands

struct Stopped {
  int exitCode = -1;
  QByteArray err;
  QJsonObject report;
  int signalsSent = 0;  // the program was still running when each was sent
};

// Starts a study of 2 × `seeds` runs of `duration` seconds, waits until the program has written
// `startedText`, sends `stopSignals` (one after the other, each after the program said it saw
// the previous one; none once it has ended), and reads the report.
Stopped stopAStudy(const std::vector<int>& stopSignals, int seeds, double duration,
                   const QByteArray& startedText) {
  testing::ensureCoreApplication();
  QTemporaryDir folder;
  const QString study = testing::writeArmTimeStudy(folder.path(), seeds, duration);
  const QString report = folder.filePath(QStringLiteral("report.json"));
  QProcess process;
  process.start(QString::fromUtf8(HANDOVER_STUDIO_BINARY),
                {QStringLiteral("--study"), study, QStringLiteral("--report"), report});
  EXPECT_TRUE(process.waitForStarted());
  Stopped stopped;
  EXPECT_TRUE(testing::waitForStandardError(process, startedText, stopped.err, kSafetyMs))
      << stopped.err.toStdString();
  const char* acknowledgements[] = {"stopping: no new run starts", "abandoning the runs"};
  for (std::size_t i = 0; i < stopSignals.size(); ++i) {
    // (kill(0, …) would signal this test's own process group.)
    if (process.state() != QProcess::Running || process.processId() <= 0) break;
    ::kill(static_cast<pid_t>(process.processId()), stopSignals[i]);
    ++stopped.signalsSent;
    // The first is always seen; a later one may come when the program has just finished.
    const bool seen =
        testing::waitForStandardError(process, acknowledgements[i], stopped.err, kSafetyMs);
    if (i == 0) {
      EXPECT_TRUE(seen) << stopped.err.toStdString();
    }
  }
  if (process.state() != QProcess::NotRunning) {
    EXPECT_TRUE(process.waitForFinished(kSafetyMs));
  }
  stopped.err += process.readAllStandardError();
  stopped.exitCode = process.exitCode();
  try {
    stopped.report = readJsonObjectFile(report);
  } catch (const ConfigError& e) {
    ADD_FAILURE() << e.what() << "\n" << stopped.err.toStdString();
  }
  return stopped;
}

void expectAValidPartialReport(const QJsonObject& report, int seeds, double duration) {
  EXPECT_FALSE(report.value(QStringLiteral("complete")).toBool());
  EXPECT_TRUE(report.value(QStringLiteral("cancelled")).toBool());
  const QJsonArray runs = report.value(QStringLiteral("runs")).toArray();
  const QJsonObject summary = report.value(QStringLiteral("summary")).toObject();
  EXPECT_EQ(summary.value(QStringLiteral("expected_runs")).toInt(), 2 * seeds);
  EXPECT_EQ(summary.value(QStringLiteral("runs")).toInt(), runs.size());
  EXPECT_LT(runs.size(), 2 * seeds);
  // Jobs 1: the finished runs are the first ones, each whole (its simulated time is the
  // study's duration: a run cut short is never reported).
  for (int i = 0; i < runs.size(); ++i) {
    const QJsonObject run = runs[i].toObject();
    EXPECT_EQ(run.value(QStringLiteral("run")).toInt(), i);
    EXPECT_NEAR(run.value(QStringLiteral("simulated_time_s")).toDouble(), duration, 0.01);
  }
  int pointRuns = 0;
  for (const QJsonValue& point : report.value(QStringLiteral("points")).toArray()) {
    pointRuns += point.toObject().value(QStringLiteral("runs")).toInt();
  }
  EXPECT_EQ(pointRuns, runs.size());
}

TEST(StudySignals, CtrlCFinishesTheRunInProgressAndWritesAValidPartialReport) {
  // 2 s runs; not a terminal: a progress line every 4 runs (200 / 50).
  const Stopped stopped = stopAStudy({SIGINT}, kSeeds, 2.0, "runs/min");
  EXPECT_EQ(stopped.exitCode, 130) << stopped.err.toStdString();
  expectAValidPartialReport(stopped.report, kSeeds, 2.0);
  // At least the runs the progress line had counted (and the one in progress, if it had begun).
  EXPECT_GE(stopped.report.value(QStringLiteral("runs")).toArray().size(), 4);
  EXPECT_THAT(stopped.err.toStdString(), HasSubstr("the report keeps every finished run"));
}

TEST(StudySignals, ASecondSigtermAbandonsTheRunInProgress) {
  // 40 runs of 30 s, one at a time: a progress line after each. Both signals go after the first
  // line, while the second run is in progress (it has just begun and takes ≈ 1 s in a release
  // build, ≈ 10 s under ASan): that run is abandoned, the report holds the first one only. A run
  // that ended between the two signals anyway (the test was descheduled that long) is a valid
  // outcome of the first signal alone; then the attempt is repeated.
  constexpr int kFewSeeds = 20;
  constexpr double kDuration = 30.0;
  bool abandoned = false;
  for (int attempt = 0; attempt < 3 && !abandoned; ++attempt) {
    const Stopped stopped = stopAStudy({SIGTERM, SIGTERM}, kFewSeeds, kDuration, "runs/min");
    EXPECT_EQ(stopped.exitCode, 130) << stopped.err.toStdString();
    expectAValidPartialReport(stopped.report, kFewSeeds, kDuration);
    const int runs =
        static_cast<int>(stopped.report.value(QStringLiteral("runs")).toArray().size());
    if (stopped.signalsSent == 2 && runs == 1) {
      EXPECT_THAT(stopped.err.toStdString(), HasSubstr("abandoning the runs in progress"));
      abandoned = true;
    } else {
      EXPECT_EQ(runs, 2) << "the first signal alone: the run in progress finished";
    }
  }
  EXPECT_TRUE(abandoned) << "no attempt abandoned a run in progress";
}

}  // namespace
}  // namespace handover::app
