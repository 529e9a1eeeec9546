// Replays of a synthetic R2H recording: made by running estimator + R2H machine + grip controller
// over synthetic fingertip wrenches (hold → the human shares the weight → pulls), recorded,
// read back and replayed. Same parameters reproduce every transition at the same tick; another
// ψ_p moves the release (lower) or removes it (higher: open loop, the pull stops when the
// recorded gripper opened).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <algorithm>
#include <atomic>
#include <cmath>

#include "app/recording/recording_reader.hpp"
#include "app/recording/recording_writer.hpp"
#include "app/recording/replay.hpp"
#include "recording_test_support.hpp"

namespace handover::app {
namespace {

constexpr double kPeriod = 0.002;
constexpr double kWeight = 0.29 * 9.81;  // object A (N)
constexpr double kDuration = 3.5;        // s
constexpr double kShareStart = 2.0;      // s: the human takes 70 % of the weight over 0.2 s
constexpr double kPullStart = 2.5;       // s: then pulls out of the gripper at 3 N/s up to 1.5 N

// Grasp frame in the world: grasp x up (world z), grasp y (the object's way out) along world x,
// grasp z (the grasping axis) along world y.
Eigen::Quaterniond graspOrientation() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitZ();
  r.col(1) = Eigen::Vector3d::UnitX();
  r.col(2) = Eigen::Vector3d::UnitY();
  return Eigen::Quaterniond(r);
}

double ramp(double t, double start, double duration) {
  return std::clamp((t - start) / duration, 0.0, 1.0);
}

// The fingertip wrenches of this tick: the load the robot carries (weight share along world −z,
// the human's pull along grasp +y) split over the two fingers, a small torsion, and a normal
// force equal to the previous grip reference plus 1 N (an ideal gripper that squeezes a bit
// more); an opened gripper (reference 0) touches nothing.
void syntheticSensors(RobotTelemetry& robot, double t, double gripReference) {
  const double carried = kWeight * (1.0 - 0.7 * ramp(t, kShareStart, 0.2));
  const double pull = 1.5 * ramp(t, kPullStart, 0.5);
  const double normal = gripReference > 0.0 ? gripReference + 1.0 : 0.0;
  const bool contact = normal > 0.0;
  const double lx = contact ? -carried : 0.0;  // grasp x component of the load
  const double ly = contact ? pull : 0.0;
  const double torsion = contact ? 0.5 * carried * 0.001 : 0.0;  // 1 mm lever
  const double w0[6] = {0.5 * lx, 0.5 * ly, 0.5 * normal, 0.0, 0.0, torsion};
  const double w1[6] = {-0.5 * lx, 0.5 * ly, 0.5 * normal, 0.0, 0.0, -torsion};
  std::copy(w0, w0 + 6, robot.wrench[0]);
  std::copy(w1, w1 + 6, robot.wrench[1]);
  const Eigen::Quaterniond q = graspOrientation();
  robot.armOrientation[0] = q.w();
  robot.armOrientation[1] = q.x();
  robot.armOrientation[2] = q.y();
  robot.armOrientation[3] = q.z();
  robot.sensorSequence = static_cast<std::uint32_t>(std::lround(t / kPeriod)) + 1;  // a new sample
  robot.sensorStamp = t;
  robot.sampleFresh = true;
  robot.inputValid = true;
  robot.gripperMeasuredForce = normal;
  robot.retreatDirection[0] = -1.0;
}

// Runs the closed loop (synthetic plant + the robot controller on recorded-row ports) and records
// it.
QString makeR2hRecording(const QTemporaryDir& dir) {
  RunMetadata metadata = testing::testMetadata(1);
  metadata.parameters = core::ControlParameters{};
  // The paper's Eq. 16 alone (no onset time for the partner's taking action): the synthetic
  // partner pulls without taking the weight first, and the release times below are ψ_p's.
  metadata.parameters.releaseOnsetTime = 0.0;
  metadata.period = kPeriod;
  metadata.robots[0].machines = {kMachineR2h};
  metadata.robots[0].initialGripReference = 4.0;
  const QString csv = dir.filePath("r2h.csv");
  RecordingWriter writer(csv, metadata);
  RecordedRobot controller(
      std::make_shared<const core::LimitSurfaceCurves>(metadata.parameters.pressureExponent),
      metadata.parameters, metadata, 0);
  double reference = metadata.robots[0].initialGripReference;
  const int rows = static_cast<int>(kDuration / kPeriod);
  for (int i = 0; i < rows; ++i) {
    TelemetryRecord record;
    record.tick = static_cast<std::uint64_t>(i);
    record.time = i * kPeriod;
    record.period = kPeriod;
    RobotTelemetry& robot = record.robots[0];
    robot.machine = static_cast<std::uint8_t>(MachineKind::R2H);
    syntheticSensors(robot, record.time, reference);
    const core::fsm::FsmOutput out = controller.step(robot, record.time, kPeriod);
    reference = robot.gripReference;
    writer.append(record);
    if (out.transition) {
      RuntimeEvent event;
      event.kind = RuntimeEvent::Kind::Transition;
      event.time = record.time;
      event.robot = 0;
      event.transition = *out.transition;
      writer.appendEvent(event);
    }
  }
  writer.finish(true);
  return csv;
}

const TransitionComparison* find(const ReplayResult& result, const std::string& to) {
  for (const TransitionComparison& c : result.comparison) {
    if (c.to == to) return &c;
  }
  return nullptr;
}

class R2hReplay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new QTemporaryDir;
    recording_ = new Recording(readRecording(makeR2hRecording(*dir_)));
  }
  static void TearDownTestSuite() {
    delete recording_;
    delete dir_;
  }
  static QTemporaryDir* dir_;
  static Recording* recording_;
};
QTemporaryDir* R2hReplay::dir_ = nullptr;
Recording* R2hReplay::recording_ = nullptr;

TEST_F(R2hReplay, SyntheticRecordingGoesInitWaitSharingReleaseEnd) {
  const std::vector<RecordedEvent> t = recording_->transitions();
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].from + ">" + t[0].to, "Init>Wait");
  EXPECT_EQ(t[1].from + ">" + t[1].to, "Wait>Sharing");
  EXPECT_EQ(t[2].from + ">" + t[2].to, "Sharing>Release");
  EXPECT_EQ(t[3].from + ">" + t[3].to, "Release>End");
  EXPECT_EQ(t[1].guard, "Eq. 14");
  EXPECT_EQ(t[2].guard, "Eq. 16");
  EXPECT_GT(t[0].time, 1.0);
  EXPECT_LT(t[0].time, kShareStart);
  EXPECT_GT(t[1].time, kShareStart);
  // Release on the pull: f_pull > ψ_p = 0.6 N at 3 N/s after 2.5 s → 2.7 s, plus the guard
  // low-pass's lag on a ramp (its time constant, sensor.guard_filter_time = 25 ms).
  EXPECT_NEAR(t[2].time, kPullStart + 0.6 / 3.0 + core::ControlParameters{}.guardFilterTime, 0.01);
}

TEST_F(R2hReplay, SameParametersReproduceEveryTransitionAndEverySignal) {
  const ReplayResult result = replayRecording(*recording_, recordedReplayOptions(*recording_));
  ASSERT_EQ(result.replayedTransitions.size(), result.recordedTransitions.size());
  EXPECT_EQ(result.moved + result.appeared + result.disappeared, 0);
  ASSERT_EQ(result.comparison.size(), 4u);
  for (const TransitionComparison& c : result.comparison) {
    EXPECT_EQ(c.status, TransitionComparison::Status::Same) << c.from << "->" << c.to;
    EXPECT_EQ(c.shift, 0.0) << c.from << "->" << c.to;
  }
  for (std::size_t i = 0; i < result.replayedTransitions.size(); ++i) {
    EXPECT_EQ(result.replayedTransitions[i].values, result.recordedTransitions[i].values);
  }
  // Bit-exact: the CSV keeps every double, so the replayed estimates and commands are the
  // recorded ones.
  ASSERT_EQ(result.records.size(), recording_->records.size());
  for (std::size_t i = 0; i < result.records.size(); i += 97) {
    testing::expectSameColumns(result.records[i], recording_->records[i], 1,
                               "row " + std::to_string(i));
  }
  const std::string report = formatReplayReport(result);
  EXPECT_NE(report.find("open loop"), std::string::npos);
  EXPECT_NE(report.find("Sharing -> Release"), std::string::npos);
}

// A recording made before a parameter existed replays with that parameter's default and says so.
TEST_F(R2hReplay, AParameterTheRecordingLacksIsNamedInTheReport) {
  QTemporaryDir copy;
  const QString csv = copy.filePath("r2h.csv");
  const QString original = dir_->filePath("r2h.csv");
  testing::writeFile(csv, testing::readFile(original));
  QJsonObject json = QJsonDocument::fromJson(testing::readFile(sidecarPathFor(original))).object();
  QJsonObject parameters = json.value("parameters").toObject();
  parameters.remove("fsm.release_onset_time");
  json.insert("parameters", parameters);
  testing::writeFile(sidecarPathFor(csv), QJsonDocument(json).toJson());
  const Recording older = readRecording(csv);
  const ReplayResult result = replayRecording(older, recordedReplayOptions(older));
  const std::string report = formatReplayReport(result);
  EXPECT_NE(report.find("parameter fsm.release_onset_time is not in this recording"),
            std::string::npos)
      << report;
}

TEST_F(R2hReplay, LowerPullThresholdMovesTheReleaseEarlier) {
  ReplayOptions options = recordedReplayOptions(*recording_);
  options.parameters.pullThreshold = 0.5;
  const ReplayResult result = replayRecording(*recording_, options);
  const TransitionComparison* release = find(result, "Release");
  ASSERT_NE(release, nullptr);
  EXPECT_EQ(release->status, TransitionComparison::Status::Moved);
  EXPECT_NEAR(release->shift, -0.1 / 3.0, 2 * kPeriod);  // 0.1 N less at 3 N/s
  EXPECT_EQ(find(result, "Wait")->status, TransitionComparison::Status::Same);
  EXPECT_EQ(find(result, "Sharing")->status, TransitionComparison::Status::Same);
  const std::string report = formatReplayReport(result);
  EXPECT_NE(report.find("fsm.pull_threshold: 0.6 -> 0.5"), std::string::npos) << report;
  EXPECT_NE(report.find("moved"), std::string::npos);
}

TEST_F(R2hReplay, HigherPullThresholdRemovesTheReleaseInThisOpenLoopRecording) {
  ReplayOptions options = recordedReplayOptions(*recording_);
  options.parameters.pullThreshold = 0.8;
  const ReplayResult result = replayRecording(*recording_, options);
  // The recorded pull ended when the recorded gripper opened (0.6 N): 0.8 N is never reached.
  const TransitionComparison* release = find(result, "Release");
  ASSERT_NE(release, nullptr);
  EXPECT_EQ(release->status, TransitionComparison::Status::Disappeared);
  EXPECT_TRUE(std::isnan(release->replayedTime));
  EXPECT_EQ(find(result, "End")->status, TransitionComparison::Status::Disappeared);
  EXPECT_EQ(result.disappeared, 2);
  EXPECT_EQ(result.replayedTransitions.size(), 2u);
}

TEST_F(R2hReplay, CancelFlagSetBeforehandStopsBeforeTheFirstRowAndComparesNothing) {
  const std::atomic<bool> cancel{true};
  ReplayOptions options = recordedReplayOptions(*recording_);
  options.cancel = &cancel;
  const ReplayResult result = replayRecording(*recording_, options);
  EXPECT_TRUE(result.cancelled);
  EXPECT_LT(result.records.size(), recording_->records.size());
  EXPECT_TRUE(result.replayedTransitions.empty());
  EXPECT_TRUE(result.comparison.empty());
  EXPECT_EQ(result.moved + result.appeared + result.disappeared, 0);
  bool noted = false;
  for (const std::string& note : result.notes) noted |= note.find("cancelled") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST_F(R2hReplay, CancelFlagNeverSetReplaysAsWithoutOne) {
  const std::atomic<bool> cancel{false};
  ReplayOptions options = recordedReplayOptions(*recording_);
  options.parameters.pullThreshold = 0.5;  // something moves, so the comparison has content
  const ReplayResult without = replayRecording(*recording_, options);
  options.cancel = &cancel;
  const ReplayResult with = replayRecording(*recording_, options);
  EXPECT_FALSE(with.cancelled);
  EXPECT_FALSE(without.cancelled);
  EXPECT_EQ(with.notes, without.notes);
  EXPECT_EQ(with.moved, without.moved);
  EXPECT_GE(with.moved, 1);
  ASSERT_EQ(with.records.size(), recording_->records.size());
  ASSERT_EQ(with.records.size(), without.records.size());
  for (std::size_t i = 0; i < with.records.size(); i += 53) {
    testing::expectSameColumns(with.records[i], without.records[i], 1, "row " + std::to_string(i));
  }
  ASSERT_EQ(with.comparison.size(), without.comparison.size());
  for (std::size_t i = 0; i < with.comparison.size(); ++i) {
    EXPECT_EQ(with.comparison[i].status, without.comparison[i].status);
    EXPECT_EQ(with.comparison[i].to, without.comparison[i].to);
    const double a = with.comparison[i].replayedTime;
    const double b = without.comparison[i].replayedTime;
    EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << a << " vs " << b;
  }
  EXPECT_EQ(formatReplayReport(with), formatReplayReport(without));
}

TEST_F(R2hReplay, ReplayOfATruncatedRecordingStillRunsAndSaysSo) {
  QTemporaryDir dir;
  const QString csv = dir.filePath("cut.csv");
  QByteArray bytes = testing::readFile(recording_->csvPath);
  bytes.truncate(bytes.size() * 2 / 3 + 7);  // ≈ 2.3 s and a partial row
  testing::writeFile(csv, bytes);
  testing::writeFile(sidecarPathFor(csv), testing::readFile(recording_->sidecarPath));
  const Recording cut = readRecording(csv);
  EXPECT_TRUE(cut.truncated);
  const ReplayResult result = replayRecording(cut, recordedReplayOptions(cut));
  EXPECT_EQ(find(result, "Sharing")->status, TransitionComparison::Status::Same);
  bool noted = false;
  for (const std::string& note : result.notes) noted |= note.find("cut off") != std::string::npos;
  EXPECT_TRUE(noted);
}

// H2R: the vision inputs (trajectory ended, ‖e‖, vision valid) and the arm's completion of the
// MoveBack motion come from the recording. The recorded arm takes 0.35 s for a 0.3 s motion.
constexpr int kMoveBackTicks = 175;

QString makeH2rRecording(const QTemporaryDir& dir) {
  RunMetadata metadata = testing::testMetadata(1);
  metadata.task = "h2r";
  metadata.parameters = core::ControlParameters{};
  metadata.period = kPeriod;
  metadata.robots[0].machines = {kMachineH2r};
  metadata.robots[0].initialGripReference = 0.0;
  const QString csv = dir.filePath("h2r.csv");
  RecordingWriter writer(csv, metadata);
  RecordedRobot controller(
      std::make_shared<const core::LimitSurfaceCurves>(metadata.parameters.pressureExponent),
      metadata.parameters, metadata, 0);
  double reference = 0.0;
  std::uint32_t running = 0;
  std::uint32_t completed = 0;
  int runningTicks = 0;
  double moveBackStart = -1.0;
  for (int i = 0; i < static_cast<int>(2.0 / kPeriod); ++i) {
    TelemetryRecord record;
    record.tick = static_cast<std::uint64_t>(i);
    record.time = i * kPeriod;
    RobotTelemetry& robot = record.robots[0];
    robot.machine = static_cast<std::uint8_t>(MachineKind::H2R);
    // The giver lets go 0.2 s after the robot starts moving back.
    const double t = record.time;
    const double share = moveBackStart < 0.0 ? 0.0 : ramp(t, moveBackStart + 0.2, 0.2);
    syntheticSensors(robot, t, reference);
    if (reference > 0.0) {  // carried share of the weight only, no pull
      const double carried = kWeight * share;
      robot.wrench[0][0] = -0.5 * carried;
      robot.wrench[1][0] = 0.5 * carried;
      robot.wrench[0][1] = robot.wrench[1][1] = 0.0;
      robot.wrench[0][5] = 0.5 * carried * 0.001;
      robot.wrench[1][5] = -robot.wrench[0][5];
    }
    robot.visionValid = true;
    robot.servoTrajectoryEnded = t >= 0.5;
    robot.servoError = std::max(0.0005, 0.004 - 0.004 * t);
    robot.completedMotionId = completed;
    const core::fsm::FsmOutput out = controller.step(robot, t, kPeriod);
    reference = robot.gripReference;
    if (out.arm.isRelativeMotion() && out.arm.motionId != running &&
        out.arm.motionId != completed) {
      running = out.arm.motionId;
      runningTicks = 0;
      moveBackStart = t;
    }
    if (running != 0 && ++runningTicks >= kMoveBackTicks) {
      completed = running;
      running = 0;
    }
    writer.append(record);
    if (out.transition) {
      RuntimeEvent event;
      event.kind = RuntimeEvent::Kind::Transition;
      event.time = t;
      event.transition = *out.transition;
      writer.appendEvent(event);
    }
  }
  writer.finish(true);
  return csv;
}

TEST(H2rReplay, VisionAndArmInputsComeFromTheRecording) {
  QTemporaryDir dir;
  const Recording recording = readRecording(makeH2rRecording(dir));
  const std::vector<RecordedEvent> t = recording.transitions();
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].to, "Grasp");
  EXPECT_EQ(t[1].to, "MoveBack");
  EXPECT_EQ(t[2].to, "Holding");
  EXPECT_NEAR(t[0].time, 0.5, 2 * kPeriod);
  EXPECT_GE(t[2].time - t[1].time, kMoveBackTicks * kPeriod - 1e-9);

  const ReplayResult same = replayRecording(recording, recordedReplayOptions(recording));
  ASSERT_EQ(same.comparison.size(), 3u);
  for (const TransitionComparison& c : same.comparison) {
    EXPECT_EQ(c.status, TransitionComparison::Status::Same) << c.to;
  }

  // A tighter ε_v waits for ‖e‖ < 0.001 m: 0.25 s later on the recorded error ramp.
  ReplayOptions tighter = recordedReplayOptions(recording);
  tighter.parameters.servoTolerance = 0.001;
  const ReplayResult later = replayRecording(recording, tighter);
  const TransitionComparison* grasp = find(later, "Grasp");
  ASSERT_NE(grasp, nullptr);
  EXPECT_EQ(grasp->status, TransitionComparison::Status::Moved);
  EXPECT_NEAR(grasp->shift, 0.25, 2 * kPeriod);
  // The replayed MoveBack still takes as long as the recorded arm took.
  const TransitionComparison* moveBack = find(later, "MoveBack");
  const TransitionComparison* holding = find(later, "Holding");
  ASSERT_NE(moveBack, nullptr);
  ASSERT_NE(holding, nullptr);
  ASSERT_FALSE(std::isnan(holding->replayedTime));
  EXPECT_GE(holding->replayedTime - moveBack->replayedTime, kMoveBackTicks * kPeriod - 1e-9);
}

}  // namespace
}  // namespace handover::app
