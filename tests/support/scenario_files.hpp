// Test support (all kinds of test): scenario and study files derived from the shipped ones,
// written to a test's temporary folder (for the commands and libraries that read a scenario from a
// file).
#pragma once

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR

namespace handover::app::testing {

// The shipped object A scenario as an R2H handover of `duration` seconds from the robot holding
// the bottle (no camera phase), named short_r2h_A, written to folder/<file>.json: the receiver
// pulls 11.5 s in and the robot releases at 12.0–12.7 s (seeds 1–24, jittered).
inline QString writeR2hFromHoldingScenario(const QString& folder, double duration,
                                           const QString& file = QStringLiteral("short_r2h")) {
  QFile in(QDir(QString::fromUtf8(HANDOVER_RESOURCE_DIR))
               .filePath(QStringLiteral("scenarios/h2r_r2h_object_A.json")));
  if (!in.open(QIODevice::ReadOnly)) return {};
  QJsonObject root = QJsonDocument::fromJson(in.readAll()).object();
  root[QStringLiteral("task")] = QStringLiteral("r2h");
  root[QStringLiteral("name")] = QStringLiteral("short_r2h_A");
  root[QStringLiteral("duration")] = duration;
  root.remove(QStringLiteral("human_giver"));
  QJsonArray robots = root[QStringLiteral("robots")].toArray();
  QJsonObject robot = robots[0].toObject();
  robot[QStringLiteral("starts_holding")] = true;
  robot[QStringLiteral("initial_grip")] = 6.0;
  robot[QStringLiteral("start_offset")] = QJsonArray{0.0, 0.0};
  robots[0] = robot;
  root[QStringLiteral("robots")] = robots;
  const QString path = QDir(folder).filePath(file + QStringLiteral(".json"));
  QFile out(path);
  if (!out.open(QIODevice::WriteOnly)) return {};
  out.write(QJsonDocument(root).toJson());
  return path;
}

// A study of `seeds` seeds × the two points fsm.release_arm_time 0.5 and 3 of the R2H from
// holding (13 s; the study's duration_s `duration`), written to folder/<file> beside the
// scenario; returns its path (empty when it cannot be written).
inline QString writeArmTimeStudy(const QString& folder, int seeds, double duration,
                                 const QString& file = QStringLiteral("study.json")) {
  if (writeR2hFromHoldingScenario(folder, 13.0).isEmpty()) return {};
  const QJsonObject study{
      {QStringLiteral("study"), QStringLiteral("arm time")},
      {QStringLiteral("scenarios"), QJsonArray{QStringLiteral("short_r2h.json")}},
      {QStringLiteral("seeds"), seeds},
      {QStringLiteral("duration_s"), duration},
      {QStringLiteral("grid"),
       QJsonObject{{QStringLiteral("fsm.release_arm_time"), QJsonArray{0.5, 3.0}}}}};
  const QString path = folder + QLatin1Char('/') + file;
  QFile out(path);
  if (!out.open(QIODevice::WriteOnly)) return {};
  out.write(QJsonDocument(study).toJson());
  return path;
}

}  // namespace handover::app::testing
