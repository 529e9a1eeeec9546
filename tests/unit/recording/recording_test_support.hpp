// Test scaffolding for the recording tests: a temporary directory, run metadata, records whose
// every column holds a distinct value, and small file helpers.
#pragma once

#include <gtest/gtest.h>

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QString>
#include <QTemporaryDir>
#include <string>

#include "app/recording/recording_format.hpp"
#include "app/runtime/telemetry.hpp"

namespace handover::app::testing {

inline RunMetadata testMetadata(int robotCount = 1) {
  RunMetadata m;
  m.scenarioName = "unit test";
  m.scenarioFile = "resources/scenarios/none.json";
  m.task = robotCount == 2 ? "r2r" : "r2h";
  m.object = "A";
  m.robotCount = robotCount;
  m.period = 0.002;
  m.carryPause = 1.5;                 // not the default either
  m.parameters.pullThreshold = 0.75;  // not the default, to see it come back
  for (int i = 0; i < robotCount; ++i) {
    RobotRunInfo robot;
    robot.machines = {robotCount == 2 ? (i == 0 ? kMachineR2rGiver : kMachineR2rReceiver)
                                      : kMachineR2h};
    robot.robot = "iiwa";
    robot.mu = 0.85 - 0.1 * i;
    robot.sigma1 = 0.02 * i;  // robot 1 (when there is one) with a constant σ1
    robot.plantMu = 0.8;      // the world's own pad, not the belief
    robot.plantDelta = 2.0e-3;
    robot.plantViscousPerArea = 3.0e8;
    robot.plantViscousSaturation = 1.2;
    robot.plantBristleStiffnessPerArea = 1.06e8;
    robot.initialGripReference = 2.5;
    robot.gripperMaxForce = 20.0 + 60.0 * i;
    robot.centreOfGravityInGrasp = {0.0, -0.045 + 0.01 * i, 0.002};
    m.robots.push_back(robot);
  }
  return m;
}

// A record whose every column gets a value derived from the row and the column index, valid for
// the column's type: flags 0/1, small integers for the integer columns, reals elsewhere.
inline TelemetryRecord patternRecord(int row, int robotCount) {
  TelemetryRecord record;
  record.robotCount = static_cast<std::uint8_t>(robotCount);
  const std::vector<TelemetryColumn> columns = telemetryColumns(robotCount);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const TelemetryColumn& column = columns[c];
    const int robot = column.robot < 0 ? 0 : column.robot;
    // Probe the field type: a fraction that survives is a real field; else try 0/1 vs integers.
    column.write(record, robot, 0.5);
    const bool real = column.read(record, robot) == 0.5;
    column.write(record, robot, 2.0);
    const bool integer = !real && column.read(record, robot) == 2.0;
    double value = 0.0;
    if (real) {
      value = (row + 1) * 0.1 + static_cast<double>(c) * 1e-3 - 1.0 / 3.0;
    } else if (integer) {
      value = static_cast<double>((row * 7 + static_cast<int>(c)) % 200);
    } else {
      value = static_cast<double>((row + static_cast<int>(c)) % 2);
    }
    column.write(record, robot, value);
  }
  record.time = row * 0.002;  // time is also a column: keep it monotonic for the flush logic
  record.tick = static_cast<std::uint64_t>(row);
  return record;
}

inline QByteArray readFile(const QString& path) {
  QFile file(path);
  EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
  return file.readAll();
}

inline void writeFile(const QString& path, const QByteArray& bytes) {
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate)) << path.toStdString();
  ASSERT_EQ(file.write(bytes), bytes.size());
}

// Expects every column of two records to be equal (NaN equals NaN).
inline void expectSameColumns(const TelemetryRecord& a, const TelemetryRecord& b, int robotCount,
                              const std::string& where) {
  for (const TelemetryColumn& column : telemetryColumns(robotCount)) {
    const int robot = column.robot < 0 ? 0 : column.robot;
    const double x = column.read(a, robot);
    const double y = column.read(b, robot);
    if (std::isnan(x) && std::isnan(y)) continue;
    EXPECT_EQ(x, y) << where << " column " << column.name;
  }
}

}  // namespace handover::app::testing
