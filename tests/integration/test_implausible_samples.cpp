// A sample no sensor can produce is a fault, not data (docs/safety.md): the shipped H2R → R2H of
// object A recorded, ten rows of its CSV set to f_z = 1e300 N on fingertip 0 at 5 s (H2R Init, no
// contact), and replayed. Without the port checks the replay enters R2H Sharing right after
// "weight acquired" and releases 11 s early; with them it holds safely for the corrupt rows,
// names the value, and every transition is the recorded one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QFile>
#include <QTemporaryDir>
#include <string>

#include "app/headless/recording_observer.hpp"
#include "app/recording/recording_reader.hpp"
#include "app/recording/recording_writer.hpp"
#include "app/recording/replay.hpp"
#include "scenario_runner_support.hpp"

namespace handover::app {
namespace {

using ::testing::HasSubstr;

// Sets column `column` to `value` in `count` rows from the first at or after `time`.
void corruptRows(const QString& csv, const QString& column, double time, int count,
                 const QByteArray& value) {
  QFile file(csv);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  QList<QByteArray> lines = file.readAll().split('\n');
  file.close();
  const QList<QByteArray> header = lines[0].split(',');
  const int target = static_cast<int>(header.indexOf(column.toUtf8()));
  const int timeColumn = static_cast<int>(header.indexOf("time [s]"));
  ASSERT_GE(target, 0);
  ASSERT_GE(timeColumn, 0);
  int changed = 0;
  for (int i = 1; i < lines.size() && changed < count; ++i) {
    QList<QByteArray> cells = lines[i].split(',');
    if (cells.size() != header.size() || cells[timeColumn].toDouble() < time - 1e-9) continue;
    cells[target] = value;
    lines[i] = cells.join(',');
    ++changed;
  }
  ASSERT_EQ(changed, count);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
  file.write(lines.join('\n'));
}

TEST(ImplausibleSamples, TenRowsOf1e300NewtonsAreASafeHoldNotAnEarlyRelease) {
  drivers::sim::ScenarioSpec spec = testing::shippedScenario("h2r_r2h_object_A.json");
  spec.duration = 25.0;  // the recorded R2H release comes at 23.7 s
  const core::ControlParameters parameters = testing::defaultParameters();
  QTemporaryDir folder;
  const QString csv = folder.filePath(QStringLiteral("run.csv"));
  {
    RecordingWriter writer(csv, recordingMetadata(spec, parameters, QStringLiteral("A")));
    const testing::ScenarioRun run = testing::runScenario(spec, parameters, 1);
    for (const TelemetryRecord& record : run.records) writer.append(record);
    for (const RuntimeEvent& event : run.events) writer.appendEvent(event);
    writer.finish(true);
  }
  corruptRows(csv, QStringLiteral("r0.f0_fz [N]"), 5.0, 10, "1e+300");
  const Recording recording = readRecording(csv);
  ASSERT_FALSE(recording.truncated);
  const ReplayResult replay = replayRecording(recording, recordedReplayOptions(recording));

  // Every transition as recorded: no early Sharing, no release before the recorded one.
  ASSERT_FALSE(replay.comparison.empty());
  double recordedRelease = -1.0;
  for (const TransitionComparison& c : replay.comparison) {
    EXPECT_EQ(c.status, TransitionComparison::Status::Same)
        << c.machine << " " << c.from << " > " << c.to << " at " << c.recordedTime << " s";
    if (c.to == "Release") recordedRelease = c.recordedTime;
  }
  EXPECT_GT(recordedRelease, 20.0);
  // One safe hold over the corrupt rows, naming the value and the range, and cleared after.
  ASSERT_EQ(replay.replayedHolds.size(), 2u);
  const RecordedEvent& entered = replay.replayedHolds[0];
  EXPECT_EQ(entered.kind, RuntimeEvent::Kind::HoldEntered);
  EXPECT_NEAR(entered.time, 5.0, 1e-6);
  EXPECT_EQ(entered.holdReason, "implausible sample");
  EXPECT_EQ(entered.holdDetail, "fingertip 0: f_z 1e+300 N outside ±200 N");
  EXPECT_EQ(replay.replayedHolds[1].kind, RuntimeEvent::Kind::HoldCleared);
  EXPECT_NEAR(replay.replayedHolds[1].time, 5.0 + 0.002 * (10 + 5), 1e-6);  // + staleness limit
  EXPECT_THAT(formatReplayReport(replay),
              HasSubstr("hold: robot 0 at 5.000 s entered implausible sample: fingertip 0: f_z "
                        "1e+300 N outside ±200 N"));
  // The rows are counted and the grip never moved while they came (gripper open in Init).
  int rejected = 0;
  for (const TelemetryRecord& r : replay.records) rejected += r.robots[0].rejectedSample != 0;
  EXPECT_EQ(rejected, 10);
}

// The fingertips' range comes from the gripper's force limit unless the sensor's entry names it
// (a scenario's robots[i].sensor.force_range / torque_range, a profile's fingertips entry); the
// recording's sidecar keeps it, so that a replay checks against the same.
TEST(ImplausibleSamples, TheFingertipRangeIsTheSensorsEntryOrFollowsFromTheGripper) {
  drivers::sim::ScenarioSpec spec = testing::shippedScenario("h2r_r2h_object_A.json");
  RobotControllerConfig config = simControllerConfig(spec, 0);
  EXPECT_DOUBLE_EQ(config.sampleLimits.fingertipForce, 2.5 * spec.robots[0].gripper.maxForce);
  spec.robots[0].sensor.forceRange = 50.0;
  spec.robots[0].sensor.torqueRange = 0.5;
  config = simControllerConfig(spec, 0);
  EXPECT_DOUBLE_EQ(config.sampleLimits.fingertipForce, 50.0);
  EXPECT_DOUBLE_EQ(config.sampleLimits.fingertipTorque, 0.5);
  const RunMetadata metadata =
      recordingMetadata(spec, testing::defaultParameters(), QStringLiteral("A"));
  EXPECT_DOUBLE_EQ(metadata.robots[0].fingertipForceRange, 50.0);
  const RobotControllerConfig replayed = recordedControllerConfig(metadata, 0);
  EXPECT_DOUBLE_EQ(replayed.sampleLimits.fingertipForce, 50.0);
  EXPECT_DOUBLE_EQ(replayed.sampleLimits.fingertipTorque, 0.5);
}

}  // namespace
}  // namespace handover::app
