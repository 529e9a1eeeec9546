// Recording round trip on the simulated world: a real H2R+R2H run is recorded, read back and
// replayed with the same parameters, which must reproduce its R2H transitions (the replay is open
// loop, so only the robot-to-human part, which needs no servo, is compared tick for tick) and,
// row by row, its estimates and the machine and state of each tick; a
// replay with a higher pull threshold moves or removes the release.
#include <gtest/gtest.h>

#include <QTemporaryDir>
#include <cmath>
#include <string>

#include "app/headless/recording_observer.hpp"
#include "app/recording/recording_reader.hpp"
#include "app/recording/recording_writer.hpp"
#include "app/recording/replay.hpp"
#include "scenario_runner_support.hpp"

namespace handover::app {
namespace {

TEST(RecordReplaySim, ReplayWithTheSameParametersReproducesTheRecordedTransitions) {
  drivers::sim::ScenarioSpec spec = testing::shippedScenario("h2r_r2h_object_B.json");
  spec.duration = 28.0;  // the R2H release comes ≈ 25 s in (camera-driven H2R first)
  const core::ControlParameters parameters = testing::defaultParameters();
  QTemporaryDir folder;
  const QString csv = folder.filePath(QStringLiteral("run.csv"));
  {
    RecordingWriter writer(csv, recordingMetadata(spec, parameters, QStringLiteral("B")));
    const testing::ScenarioRun run = testing::runScenario(spec, parameters, 1);
    for (const TelemetryRecord& record : run.records) writer.append(record);
    for (const RuntimeEvent& event : run.events) writer.appendEvent(event);
    writer.finish(true);
  }
  const Recording recording = readRecording(csv);
  ASSERT_FALSE(recording.truncated);
  const ReplayResult same = replayRecording(recording, recordedReplayOptions(recording));
  int compared = 0;
  for (const TransitionComparison& c : same.comparison) {
    if (c.machine != "R2H") continue;
    ++compared;
    EXPECT_EQ(c.status, TransitionComparison::Status::Same) << c.from << " > " << c.to;
    EXPECT_NEAR(c.shift, 0.0, 1e-9) << c.from << " > " << c.to;
  }
  EXPECT_EQ(compared, 6);  // Init>Wait, Wait>Sharing, Sharing>Wait, Wait>Sharing, Release, End
  // Row by row the replayed estimates are the recorded ones (the same estimator on the same
  // signals, finger offset included) and each row names the machine and state that ran in it.
  ASSERT_EQ(same.records.size(), recording.records.size());
  int differing = 0;
  for (std::size_t row = 0; row < recording.records.size(); ++row) {
    const RobotTelemetry& live = recording.records[row].robots[0];
    const RobotTelemetry& replayed = same.records[row].robots[0];
    const bool equal = live.slipVelocity == replayed.slipVelocity &&
                       live.minGripForce == replayed.minGripForce &&
                       live.machine == replayed.machine && live.fsmState == replayed.fsmState;
    if (!equal && differing++ == 0) {
      ADD_FAILURE() << "row " << row << " (t = " << recording.records[row].time << " s): omega "
                    << live.slipVelocity << " vs " << replayed.slipVelocity << ", f_nLS "
                    << live.minGripForce << " vs " << replayed.minGripForce << ", machine/state "
                    << int(live.machine) << "/" << int(live.fsmState) << " vs "
                    << int(replayed.machine) << "/" << int(replayed.fsmState);
    }
  }
  EXPECT_EQ(differing, 0);

  ReplayOptions stricter = recordedReplayOptions(recording);
  stricter.parameters.liftThreshold = 5.0;  // ψ_z: the recorded lift no longer releases
  stricter.parameters.pullThreshold = 5.0;
  const ReplayResult changed = replayRecording(recording, stricter);
  EXPECT_GE(changed.moved + changed.disappeared, 1);
}

}  // namespace
}  // namespace handover::app
