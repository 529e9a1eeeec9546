// Test support for the study commands as separate processes: the program under test, a study
// file of short runs, and a process whose standard error is read until a text appears.
#pragma once

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <memory>

#include "scenario_files.hpp"

namespace handover::app::testing {

// QProcess needs an application object; the tests have none of their own.
inline void ensureCoreApplication() {
  if (QCoreApplication::instance() != nullptr) return;
  static int argc = 1;
  static char name[] = "study_process_test";
  static char* argv[] = {name, nullptr};
  static QCoreApplication application(argc, argv);
}

// A study of `seeds` seeds × the two points fsm.release_arm_time 0.5 and 3 of the R2H from
// holding (13 s; the study's duration_s `duration`), written to folder/<file>; returns its path.
inline QString writeArmTimeStudy(const QString& folder, int seeds, double duration,
                                 const QString& file = QStringLiteral("study.json")) {
  writeR2hFromHoldingScenario(folder, 13.0);
  const QJsonObject study{
      {QStringLiteral("study"), QStringLiteral("arm time")},
      {QStringLiteral("scenarios"), QJsonArray{QStringLiteral("short_r2h.json")}},
      {QStringLiteral("seeds"), seeds},
      {QStringLiteral("duration_s"), duration},
      {QStringLiteral("grid"),
       QJsonObject{{QStringLiteral("fsm.release_arm_time"), QJsonArray{0.5, 3.0}}}}};
  const QString path = folder + QLatin1Char('/') + file;
  QFile out(path);
  EXPECT_TRUE(out.open(QIODevice::WriteOnly));
  out.write(QJsonDocument(study).toJson());
  return path;
}

// Reads the process's standard error into `seen` until it contains `text` or the process ends;
// the deadline is a safety net only. True when the text appeared.
inline bool waitForStandardError(QProcess& process, const QByteArray& text, QByteArray& seen,
                                 int safetyMilliseconds) {
  const QDeadlineTimer deadline(safetyMilliseconds);
  while (!seen.contains(text)) {
    if (process.state() == QProcess::NotRunning || deadline.hasExpired()) {
      seen += process.readAllStandardError();
      return seen.contains(text);
    }
    process.waitForReadyRead(200);
    seen += process.readAllStandardError();
  }
  return true;
}

}  // namespace handover::app::testing
