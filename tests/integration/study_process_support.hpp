// Test support for the studies: the application object QProcess needs, a process whose standard
// error is read until a text appears, a report's runs without their wall times (the study files
// they run are tests/support/scenario_files.hpp's).
#pragma once

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QJsonArray>
#include <QJsonObject>
#include <QProcess>
#include <QString>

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

// Reads the process's standard error into `seen` until it contains `text` or the process ends;
// the deadline is a safety net only. True when the text appeared.
inline bool waitForStandardError(QProcess& process, const QByteArray& text, QByteArray& seen,
                                 int safetyMilliseconds) {
  // waitForReadyRead wakes on the current read channel only: standard error, else it would sleep
  // its whole interval while the program writes there (and a signal meant for the run in
  // progress would reach the next one).
  process.setReadChannel(QProcess::StandardError);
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

// A report's run entries without their wall times (the one figure two runs of the same study
// may differ in).
inline QJsonArray runsWithoutWallTime(const QJsonObject& report) {
  QJsonArray runs;
  for (const QJsonValue& value : report.value(QStringLiteral("runs")).toArray()) {
    QJsonObject run = value.toObject();
    run.remove(QStringLiteral("wall_time_s"));
    runs.append(run);
  }
  return runs;
}

}  // namespace handover::app::testing
