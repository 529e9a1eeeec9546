// Test support: scenario files derived from the shipped ones, written to a test's temporary
// folder (for the commands and libraries that read a scenario from a file).
#pragma once

#include <gtest/gtest.h>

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
  EXPECT_TRUE(in.open(QIODevice::ReadOnly));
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
  EXPECT_TRUE(out.open(QIODevice::WriteOnly));
  out.write(QJsonDocument(root).toJson());
  return path;
}

}  // namespace handover::app::testing
