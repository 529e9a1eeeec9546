// RecordingWriter → readRecording round trips (every column, events, parameters, metadata) and
// the reader's handling of damaged recordings: truncation, corrupt rows, bad headers and sidecars.
#include <gtest/gtest.h>

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <cmath>
#include <limits>

#include "app/recording/recording_reader.hpp"
#include "app/recording/recording_writer.hpp"
#include "recording_test_support.hpp"

namespace handover::app {
namespace {

using testing::expectSameColumns;
using testing::patternRecord;
using testing::readFile;
using testing::testMetadata;
using testing::writeFile;

core::fsm::TransitionEvent sampleTransition(double time) {
  core::fsm::TransitionEvent t;
  t.time = time;
  t.machine = "R2H";
  t.from = "Sharing";
  t.to = "Release";
  t.fromState = 2;
  t.toState = 3;
  t.guard = "Eq. 16";
  t.values[0] = {"f_z^w", -0.25};
  t.values[1] = {"f_pull", std::numeric_limits<double>::quiet_NaN()};
  t.valueCount = 2;
  return t;
}

// Writes `rows` pattern rows and three events, finishes, and returns the CSV path.
QString writeSample(const QTemporaryDir& dir, int robotCount, int rows, bool finish = true) {
  const QString csv = dir.filePath(QStringLiteral("run.csv"));
  RecordingWriter writer(csv, testMetadata(robotCount));
  for (int i = 0; i < rows; ++i) writer.append(patternRecord(i, robotCount));
  RuntimeEvent transition;
  transition.kind = RuntimeEvent::Kind::Transition;
  transition.time = 0.5;
  transition.robot = static_cast<std::uint8_t>(robotCount - 1);
  transition.transition = sampleTransition(0.5);
  writer.appendEvent(transition);
  RuntimeEvent hold;
  hold.kind = RuntimeEvent::Kind::HoldEntered;
  hold.time = 0.6;
  hold.reason = HoldReason::SensorSilent;
  writer.appendEvent(hold);
  RuntimeEvent adopted;
  adopted.kind = RuntimeEvent::Kind::ParametersAdopted;
  adopted.time = 0.7;
  adopted.parameterVersion = 42;
  writer.appendEvent(adopted);
  if (finish) writer.finish(true, 3, 1);
  return csv;
}

class RecordingIo : public ::testing::TestWithParam<int> {};

TEST_P(RecordingIo, RoundTripReproducesEveryColumnEventAndParameter) {
  const int robotCount = GetParam();
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString csv = dir.filePath(QStringLiteral("run.csv"));
  std::vector<TelemetryRecord> written;
  {
    RecordingWriter writer(csv, testMetadata(robotCount));
    for (int i = 0; i < 50; ++i) written.push_back(patternRecord(i, robotCount));
    // Awkward reals: non-finite, denormal, huge, negative zero.
    written[3].robots[0].slipVelocity = std::numeric_limits<double>::quiet_NaN();
    written[4].robots[0].pullForce = std::numeric_limits<double>::infinity();
    written[5].robots[robotCount - 1].verticalForce = -std::numeric_limits<double>::infinity();
    written[6].robots[0].wrench[1][5] = 4.9e-324;
    written[7].objectAngle = -1.7976931348623157e308;
    written[8].robots[0].trueSlipRate = -0.0;
    for (const TelemetryRecord& r : written) writer.append(r);
    RuntimeEvent transition;
    transition.kind = RuntimeEvent::Kind::Transition;
    transition.time = 0.05;
    transition.robot = static_cast<std::uint8_t>(robotCount - 1);
    transition.transition = sampleTransition(0.05);
    writer.appendEvent(transition);
    writer.finish(true, 7, 2);
  }
  const Recording recording = readRecording(csv);
  EXPECT_FALSE(recording.truncated);
  EXPECT_TRUE(recording.warnings.size() == 1) << "only the drop warning";
  ASSERT_EQ(recording.records.size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    expectSameColumns(written[i], recording.records[i], robotCount, "row " + std::to_string(i));
    EXPECT_EQ(recording.records[i].robotCount, robotCount);
  }
  EXPECT_TRUE(std::signbit(recording.records[8].robots[0].trueSlipRate));

  const RunMetadata& m = recording.metadata();
  EXPECT_EQ(m.robotCount, robotCount);
  EXPECT_EQ(m.scenarioName, "unit test");
  EXPECT_EQ(m.scenarioFile, "resources/scenarios/none.json");
  EXPECT_EQ(m.object, "A");
  EXPECT_DOUBLE_EQ(m.period, 0.002);
  ASSERT_EQ(static_cast<int>(m.robots.size()), robotCount);
  EXPECT_EQ(m.robots[0].machines, testMetadata(robotCount).robots[0].machines);
  EXPECT_DOUBLE_EQ(m.robots[robotCount - 1].mu, 0.85 - 0.1 * (robotCount - 1));
  EXPECT_DOUBLE_EQ(m.robots[0].initialGripReference, 2.5);
  // What configures the same controller again in a replay (app/control/robot_controller.hpp).
  EXPECT_DOUBLE_EQ(m.carryPause, 1.5);
  EXPECT_DOUBLE_EQ(m.robots[robotCount - 1].gripperMaxForce, 20.0 + 60.0 * (robotCount - 1));
  EXPECT_DOUBLE_EQ(m.robots[robotCount - 1].centreOfGravityInGrasp[1],
                   -0.045 + 0.01 * (robotCount - 1));
  EXPECT_DOUBLE_EQ(m.robots[0].centreOfGravityInGrasp[2], 0.002);
  const core::ControlParameters expected = testMetadata(robotCount).parameters;
  for (const core::ParameterBinding& binding : core::parameterBindings()) {
    EXPECT_EQ(recording.parameters().*binding.member, expected.*binding.member) << binding.key;
  }
  EXPECT_EQ(recording.parameters().pullThreshold, 0.75);

  ASSERT_EQ(recording.events().size(), 1u);
  const RecordedEvent& e = recording.events()[0];
  EXPECT_EQ(e.kind, RuntimeEvent::Kind::Transition);
  EXPECT_EQ(e.robot, robotCount - 1);
  EXPECT_DOUBLE_EQ(e.time, 0.05);
  EXPECT_EQ(e.machine, "R2H");
  EXPECT_EQ(e.from, "Sharing");
  EXPECT_EQ(e.to, "Release");
  EXPECT_EQ(e.fromState, 2);
  EXPECT_EQ(e.toState, 3);
  EXPECT_EQ(e.guard, "Eq. 16");
  ASSERT_EQ(e.values.size(), 2u);
  EXPECT_EQ(e.values[0].first, "f_z^w");
  EXPECT_DOUBLE_EQ(e.values[0].second, -0.25);
  EXPECT_TRUE(std::isnan(e.values[1].second));

  const RecordingSummary& s = recording.sidecar.summary;
  EXPECT_EQ(s.rowsWritten, written.size());
  EXPECT_EQ(s.droppedRows, 7u);
  EXPECT_EQ(s.droppedEvents, 2u);
  EXPECT_TRUE(s.complete);
  EXPECT_TRUE(s.endedNormally);
  EXPECT_EQ(recording.sidecar.softwareVersion, softwareVersion());
  EXPECT_NE(recording.sidecar.softwareVersion, "unknown");
}

INSTANTIATE_TEST_SUITE_P(OneAndTwoRobots, RecordingIo, ::testing::Values(1, 2));

TEST(RecordingFormat, HeaderNamesEveryColumnWithItsUnitOnOneLine) {
  QTemporaryDir dir;
  const QString csv = writeSample(dir, 2, 2);
  const QByteArray bytes = readFile(csv);
  const QList<QByteArray> lines = bytes.split('\n');
  ASSERT_GE(lines.size(), 3);
  const QList<QByteArray> cells = lines[0].split(',');
  const std::vector<TelemetryColumn> columns = telemetryColumns(2);
  ASSERT_EQ(static_cast<std::size_t>(cells.size()), columns.size());
  EXPECT_EQ(cells[0].toStdString(), "tick [1]");
  EXPECT_EQ(cells[1].toStdString(), "time [s]");
  for (std::size_t i = 0; i < columns.size(); ++i) {
    EXPECT_EQ(cells[static_cast<int>(i)].toStdString(),
              columns[i].name + " [" + columns[i].unit + "]");
  }
  // Every row is numeric, same width as the header; the file ends with a line end.
  EXPECT_EQ(lines[1].split(',').size(), cells.size());
  EXPECT_TRUE(bytes.endsWith('\n'));
  EXPECT_TRUE(bytes.contains("r1.f0_fx [N]"));
}

TEST(RecordingFormat, SidecarHoldsVersionScenarioTaskParametersEventsAndEnd) {
  QTemporaryDir dir;
  const QString csv = writeSample(dir, 1, 10);
  const QJsonObject json = QJsonDocument::fromJson(readFile(sidecarPathFor(csv))).object();
  EXPECT_EQ(json.value("software_version").toString().toStdString(), softwareVersion());
  EXPECT_EQ(json.value("scenario").toObject().value("name").toString(), "unit test");
  EXPECT_EQ(json.value("task").toString(), "r2h");
  EXPECT_EQ(json.value("csv").toString(), "run.csv");
  const QJsonObject parameters = json.value("parameters").toObject();
  EXPECT_EQ(static_cast<std::size_t>(parameters.size()), core::parameterBindings().size());
  for (const core::ParameterBinding& binding : core::parameterBindings()) {
    EXPECT_TRUE(parameters.contains(QString::fromUtf8(binding.key.data()))) << binding.key;
  }
  EXPECT_DOUBLE_EQ(parameters.value("fsm.pull_threshold").toDouble(), 0.75);
  EXPECT_EQ(json.value("events").toArray().size(), 3);
  EXPECT_EQ(json.value("dropped_rows").toInt(), 3);
  EXPECT_TRUE(json.value("ended_normally").toBool());
  EXPECT_TRUE(json.value("complete").toBool());
  const QJsonObject robot = json.value("robots").toArray().at(0).toObject();
  EXPECT_DOUBLE_EQ(robot.value("mu").toDouble(), 0.85);
  EXPECT_TRUE(robot.contains("delta"));
  EXPECT_TRUE(robot.contains("viscous_per_area"));
  EXPECT_TRUE(robot.contains("sigma1"));
  EXPECT_TRUE(robot.contains("finger_offset"));
  // What the world's pad was, beside what the controller believed.
  const QJsonObject plant = robot.value("plant").toObject();
  EXPECT_DOUBLE_EQ(plant.value("mu").toDouble(), 0.8);
  EXPECT_DOUBLE_EQ(plant.value("delta").toDouble(), 2.0e-3);
  EXPECT_DOUBLE_EQ(plant.value("viscous_per_area").toDouble(), 3.0e8);
  EXPECT_DOUBLE_EQ(plant.value("viscous_saturation").toDouble(), 1.2);
  EXPECT_DOUBLE_EQ(plant.value("bristle_stiffness_per_area").toDouble(), 1.06e8);

  const Recording recording = readRecording(csv);
  ASSERT_EQ(recording.metadata().robots.size(), 1u);
  EXPECT_DOUBLE_EQ(recording.metadata().robots[0].plantMu, 0.8);
  EXPECT_DOUBLE_EQ(recording.metadata().robots[0].plantViscousPerArea, 3.0e8);
  EXPECT_DOUBLE_EQ(recording.metadata().robots[0].plantBristleStiffnessPerArea, 1.06e8);
  EXPECT_DOUBLE_EQ(recording.metadata().robots[0].mu, 0.85);
  ASSERT_EQ(recording.events().size(), 3u);
  EXPECT_EQ(recording.events()[1].kind, RuntimeEvent::Kind::HoldEntered);
  EXPECT_EQ(recording.events()[1].holdReason, holdReasonName(HoldReason::SensorSilent));
  EXPECT_EQ(recording.events()[2].parameterVersion, 42u);
  EXPECT_EQ(recording.transitions().size(), 1u);
}

TEST(RecordingReader, LastRowCutMidLineLoadsUpToTheLastCompleteRowWithAWarning) {
  QTemporaryDir dir;
  const QString csv = writeSample(dir, 1, 20);
  QByteArray bytes = readFile(csv);
  bytes.chop(1);                                          // the last line end
  bytes.chop(bytes.size() - bytes.lastIndexOf(',') - 3);  // and part of the last row
  writeFile(csv, bytes);
  const Recording recording = readRecording(csv);
  EXPECT_TRUE(recording.truncated);
  EXPECT_EQ(recording.truncatedLine, 21);  // header + 20 rows: row 20 is line 21
  ASSERT_EQ(recording.records.size(), 19u);
  expectSameColumns(recording.records.back(), patternRecord(18, 1), 1, "last row");
  ASSERT_FALSE(recording.warnings.empty());
  EXPECT_NE(recording.warnings.front().find("cut off"), std::string::npos);
}

// The same recording with "\r\n" line ends (beside it, with its own copy of the sidecar).
QString crlfCopy(const QTemporaryDir& dir, const QString& csv, const QByteArray& bytes) {
  const QString copy = dir.filePath(QStringLiteral("crlf.csv"));
  QByteArray crlf = bytes;
  crlf.replace("\n", "\r\n");
  writeFile(copy, crlf);
  writeFile(sidecarPathFor(copy), readFile(sidecarPathFor(csv)));
  return copy;
}

TEST(RecordingReader, CrLfLineEndsReadExactlyAsLf) {
  QTemporaryDir dir;
  const QString csv = writeSample(dir, 2, 30);
  const QByteArray bytes = readFile(csv);
  ASSERT_FALSE(bytes.contains('\r'));
  const QString copy = crlfCopy(dir, csv, bytes);
  ASSERT_EQ(readFile(copy).count('\r'), bytes.count('\n'));

  const Recording lf = readRecording(csv);
  const Recording crlf = readRecording(copy);
  EXPECT_FALSE(crlf.truncated);
  EXPECT_EQ(crlf.warnings, lf.warnings);
  ASSERT_EQ(lf.records.size(), 30u);
  ASSERT_EQ(crlf.records.size(), lf.records.size());
  for (std::size_t i = 0; i < lf.records.size(); ++i) {
    expectSameColumns(crlf.records[i], lf.records[i], 2, "row " + std::to_string(i));
  }
  ASSERT_EQ(crlf.events().size(), lf.events().size());
  for (std::size_t i = 0; i < lf.events().size(); ++i) {
    EXPECT_EQ(crlf.events()[i].kind, lf.events()[i].kind);
    EXPECT_EQ(crlf.events()[i].time, lf.events()[i].time);
    EXPECT_EQ(crlf.events()[i].robot, lf.events()[i].robot);
    EXPECT_EQ(crlf.events()[i].guard, lf.events()[i].guard);
  }
  EXPECT_EQ(crlf.metadata().robotCount, 2);
}

TEST(RecordingReader, CrLfFileCutMidRowOrAfterItsCarriageReturnIsTruncated) {
  QTemporaryDir dir;
  const QString csv = writeSample(dir, 1, 20);
  QByteArray bytes = readFile(csv);
  bytes.chop(1);                                          // the last line end
  bytes.chop(bytes.size() - bytes.lastIndexOf(',') - 3);  // and part of the last row
  const QString copy = crlfCopy(dir, csv, bytes);
  Recording recording = readRecording(copy);
  EXPECT_TRUE(recording.truncated);
  EXPECT_EQ(recording.truncatedLine, 21);  // header + 20 rows: row 20 is line 21
  ASSERT_EQ(recording.records.size(), 19u);
  expectSameColumns(recording.records.back(), patternRecord(18, 1), 1, "last row");

  // A complete last row whose "\n" is missing after its "\r" is still cut off.
  QByteArray cutAfterReturn = readFile(crlfCopy(dir, csv, readFile(csv)));
  ASSERT_TRUE(cutAfterReturn.endsWith("\r\n"));
  cutAfterReturn.chop(1);
  writeFile(copy, cutAfterReturn);
  recording = readRecording(copy);
  EXPECT_TRUE(recording.truncated);
  EXPECT_EQ(recording.truncatedLine, 21);
  EXPECT_EQ(recording.records.size(), 19u);
}

TEST(RecordingReader, CorruptMiddleRowFailsNamingFileLineAndColumn) {
  QTemporaryDir dir;
  const QString csv = writeSample(dir, 1, 20);
  QList<QByteArray> lines = readFile(csv).split('\n');
  QList<QByteArray> cells = lines[6].split(',');
  cells[4] = "1.2.3";
  lines[6] = cells.join(',');
  writeFile(csv, lines.join('\n'));
  try {
    readRecording(csv);
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("run.csv"), std::string::npos) << what;
    EXPECT_NE(what.find("line 7"), std::string::npos) << what;
    EXPECT_NE(what.find("column 5 (loop_execution)"), std::string::npos) << what;
    EXPECT_NE(what.find("not a number"), std::string::npos) << what;
  }
}

TEST(RecordingReader, MiddleRowWithWrongColumnCountFails) {
  QTemporaryDir dir;
  const QString csv = writeSample(dir, 1, 20);
  QList<QByteArray> lines = readFile(csv).split('\n');
  lines[10] = lines[10] + ",1";
  lines[12] = lines[12].left(lines[12].lastIndexOf(','));
  writeFile(csv, lines.join('\n'));
  EXPECT_THROW(
      {
        try {
          readRecording(csv);
        } catch (const RecordingError& error) {
          EXPECT_NE(std::string(error.what()).find("line 11: wrong column count"),
                    std::string::npos)
              << error.what();
          throw;
        }
      },
      RecordingError);
  lines[10] = lines[10].left(lines[10].size() - 2);
  writeFile(csv, lines.join('\n'));
  try {
    readRecording(csv);
    FAIL() << "no error";
  } catch (const RecordingError& error) {
    EXPECT_NE(std::string(error.what()).find("line 13: wrong column count"), std::string::npos)
        << error.what();
  }
}

TEST(RecordingReader, EmptyCellOrValueThatDoesNotFitItsFieldFails) {
  QTemporaryDir dir;
  const QString csv = writeSample(dir, 1, 5);
  const QList<QByteArray> original = readFile(csv).split('\n');
  const auto withCell = [&](int column, const QByteArray& value) {
    QList<QByteArray> lines = original;
    QList<QByteArray> cells = lines[2].split(',');
    cells[column] = value;
    lines[2] = cells.join(',');
    writeFile(csv, lines.join('\n'));
  };
  withCell(3, "");
  EXPECT_THROW(readRecording(csv), RecordingError);
  withCell(5, "0.5");  // loop_overrun is a flag
  try {
    readRecording(csv);
    FAIL() << "no error";
  } catch (const RecordingError& error) {
    EXPECT_NE(std::string(error.what()).find("line 3: column 6 (loop_overrun)"), std::string::npos)
        << error.what();
  }
}

TEST(RecordingReader, HeaderThatDoesNotMatchFailsNamingTheColumn) {
  QTemporaryDir dir;
  const QString csv = writeSample(dir, 1, 3);
  QByteArray bytes = readFile(csv);
  bytes.replace("time [s]", "time [ms]");
  writeFile(csv, bytes);
  try {
    readRecording(csv);
    FAIL() << "no error";
  } catch (const RecordingError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("line 1: header does not match"), std::string::npos) << what;
    EXPECT_NE(what.find("column 2 is \"time [ms]\", expected \"time [s]\""), std::string::npos)
        << what;
  }
  // A one-robot CSV under a sidecar that says two robots.
  const QString two = writeSample(dir, 2, 3);
  QTemporaryDir other;
  const QString oneCsv = writeSample(other, 1, 3);
  writeFile(two, readFile(oneCsv));
  EXPECT_THROW(readRecording(two), RecordingError);
}

// A recording made before a column was added (recordingColumnAddedLater) still opens: the
// column reads as 0 and a warning says which; any other missing column is an error.
TEST(RecordingReader, ARecordingFromBeforeAColumnWasAddedOpensWithAWarning) {
  for (const int robots : {1, 2}) {
    QTemporaryDir dir;
    const QString csv = writeSample(dir, robots, 3);
    const QList<QByteArray> lines = readFile(csv).split('\n');
    const QList<QByteArray> header = lines[0].split(',');
    QList<int> dropped;
    for (int i = 0; i < header.size(); ++i) {
      if (header[i].endsWith(".grasping [1]") || header[i].endsWith(".rejected_sample [1]")) {
        dropped.push_back(i);
      }
    }
    ASSERT_EQ(dropped.size(), 2 * robots);
    QByteArray older;
    for (const QByteArray& line : lines) {
      if (line.isEmpty()) continue;
      QList<QByteArray> cells = line.split(',');
      for (int k = static_cast<int>(dropped.size()) - 1; k >= 0; --k) cells.removeAt(dropped[k]);
      older += cells.join(',') + '\n';
    }
    writeFile(csv, older);
    const Recording recording = readRecording(csv);
    ASSERT_EQ(recording.records.size(), 3u);
    EXPECT_EQ(recording.records[2].robots[robots - 1].grasping, false);
    EXPECT_EQ(recording.records[2].robots[robots - 1].rejectedSample, 0);
    bool warned = false;
    for (const std::string& w : recording.warnings) {
      warned = warned || w.find("made before the columns r0.grasping, r0.rejected_sample") !=
                             std::string::npos;
    }
    EXPECT_TRUE(warned);
  }
  // Without another column it is still refused, naming the column.
  QTemporaryDir dir;
  const QString csv = writeSample(dir, 1, 3);
  QByteArray bytes = readFile(csv);
  bytes.replace("r0.vision_stamp [s],", "");
  writeFile(csv, bytes);
  EXPECT_THROW(readRecording(csv), RecordingError);
}

TEST(RecordingReader, MissingOrGarbledSidecarFails) {
  QTemporaryDir dir;
  const QString csv = writeSample(dir, 1, 3);
  const QString sidecar = sidecarPathFor(csv);
  const QByteArray good = readFile(sidecar);

  QFile::remove(sidecar);
  try {
    readRecording(csv);
    FAIL() << "no error";
  } catch (const RecordingError& error) {
    EXPECT_NE(std::string(error.what()).find("run.json: recording sidecar not found"),
              std::string::npos)
        << error.what();
  }

  writeFile(sidecar, good.left(good.size() / 2));  // half a file
  try {
    readRecording(csv);
    FAIL() << "no error";
  } catch (const RecordingError& error) {
    EXPECT_NE(std::string(error.what()).find("not valid JSON"), std::string::npos) << error.what();
  }

  QJsonObject json = QJsonDocument::fromJson(good).object();
  QJsonObject parameters = json.value("parameters").toObject();
  parameters.insert("fsm.pull_threshold", "0.6 N");
  json.insert("parameters", parameters);
  writeFile(sidecar, QJsonDocument(json).toJson());
  try {
    readRecording(csv);
    FAIL() << "no error";
  } catch (const RecordingError& error) {
    EXPECT_NE(std::string(error.what()).find("parameters.fsm.pull_threshold"), std::string::npos)
        << error.what();
  }

  json = QJsonDocument::fromJson(good).object();
  json.insert("robot_count", "one");
  writeFile(sidecar, QJsonDocument(json).toJson());
  EXPECT_THROW(readRecording(csv), RecordingError);

  QFile::remove(csv);
  writeFile(sidecar, good);
  EXPECT_THROW(readRecording(csv), RecordingError);
}

// A recording made before a parameter existed (its sidecar lacks the key) still opens: the
// parameter takes its default and is listed, so a replay can say so.
TEST(RecordingReader, AParameterTheSidecarLacksTakesItsDefaultAndIsListed) {
  QTemporaryDir dir;
  const QString csv = writeSample(dir, 1, 3);
  const QString sidecar = sidecarPathFor(csv);
  QJsonObject json = QJsonDocument::fromJson(readFile(sidecar)).object();
  QJsonObject parameters = json.value("parameters").toObject();
  ASSERT_TRUE(parameters.contains("fsm.release_onset_time"));
  parameters.insert("fsm.release_onset_time", 0.9);  // keys that are there are read …
  parameters.remove("sensor.noise_margin");          // … and one added after the recording
  json.insert("parameters", parameters);
  writeFile(sidecar, QJsonDocument(json).toJson());
  const Recording recording = readRecording(csv);
  EXPECT_EQ(recording.parameters().releaseOnsetTime, 0.9);
  EXPECT_EQ(recording.parameters().noiseMargin, core::ControlParameters{}.noiseMargin);
  EXPECT_EQ(recording.metadata().defaultedParameters,
            std::vector<std::string>{"sensor.noise_margin"});
}

// A sidecar from before the controller's configuration was recorded: the replay's controller
// gets no device clamp, no regrasp target and the task's usual 2 s carry pause.
TEST(RecordingReader, ASidecarWithoutTheControllersConfigurationReadsItsDefaults) {
  QTemporaryDir dir;
  const QString csv = writeSample(dir, 1, 3);
  const QString sidecar = sidecarPathFor(csv);
  QJsonObject json = QJsonDocument::fromJson(readFile(sidecar)).object();
  ASSERT_TRUE(json.contains("carry_pause"));
  json.remove("carry_pause");
  QJsonArray robots = json.value("robots").toArray();
  QJsonObject robot = robots[0].toObject();
  ASSERT_TRUE(robot.contains("gripper_max_force"));
  robot.remove("gripper_max_force");
  robot.remove("centre_of_gravity_in_grasp");
  QJsonObject plant = robot.value("plant").toObject();
  ASSERT_TRUE(plant.contains("bristle_stiffness_per_area"));
  plant.remove("bristle_stiffness_per_area");  // absent from older sidecars
  robot.insert("plant", plant);
  robots[0] = robot;
  json.insert("robots", robots);
  writeFile(sidecar, QJsonDocument(json).toJson());
  const RunMetadata m = readRecording(csv).metadata();
  EXPECT_TRUE(std::isnan(m.robots[0].plantBristleStiffnessPerArea));
  EXPECT_DOUBLE_EQ(m.robots[0].plantViscousSaturation, 1.2);
  EXPECT_DOUBLE_EQ(m.carryPause, 2.0);
  EXPECT_TRUE(std::isinf(m.robots[0].gripperMaxForce));
  EXPECT_EQ(m.robots[0].centreOfGravityInGrasp, (std::array<double, 3>{0.0, 0.0, 0.0}));
  // A malformed one is named.
  robot.insert("centre_of_gravity_in_grasp", QJsonArray{0.0, 1.0});
  robots[0] = robot;
  json.insert("robots", robots);
  writeFile(sidecar, QJsonDocument(json).toJson());
  try {
    readRecording(csv);
    ADD_FAILURE() << "no error";
  } catch (const RecordingError& error) {
    EXPECT_NE(std::string(error.what()).find("centre_of_gravity_in_grasp"), std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find("needs 3 numbers"), std::string::npos) << error.what();
  }
}

TEST(RecordingWriter, RowsAreFlushedEveryQuarterSecondSoACrashLeavesAReadablePrefix) {
  QTemporaryDir dir;
  const QString csv = dir.filePath(QStringLiteral("run.csv"));
  RecordingWriter writer(csv, testMetadata(1));
  // Rows 1/512 s apart (exact in binary): flushes at rows 128 (0.25 s) and 256 (0.5 s).
  for (int i = 0; i < 300; ++i) {
    TelemetryRecord record = patternRecord(i, 1);
    record.time = i / 512.0;
    writer.append(record);
  }
  // The writer is still open (as if the process died now): what is on disk?
  const Recording onDisk = readRecording(csv);
  EXPECT_EQ(onDisk.records.size(), 257u);
  EXPECT_FALSE(onDisk.truncated);
  EXPECT_FALSE(onDisk.sidecar.summary.complete);
  EXPECT_FALSE(onDisk.warnings.empty());
  writer.flush();
  EXPECT_EQ(readRecording(csv).records.size(), 300u);
}

TEST(RecordingWriter, SidecarIsReplacedAtomicallyAndNoTemporaryFileIsLeft) {
  QTemporaryDir dir;
  const QString csv = dir.filePath(QStringLiteral("run.csv"));
  {
    RecordingWriter writer(csv, testMetadata(1));
    // Before finish the sidecar already exists and is complete JSON, marked not final.
    const QJsonObject early = QJsonDocument::fromJson(readFile(writer.sidecarPath())).object();
    ASSERT_FALSE(early.isEmpty());
    EXPECT_FALSE(early.value("complete").toBool());
    EXPECT_FALSE(early.value("ended_normally").toBool());
    writer.append(patternRecord(0, 1));
    RuntimeEvent event;
    event.kind = RuntimeEvent::Kind::Finished;
    writer.appendEvent(event);
    writer.flush();  // events arrived: the sidecar is rewritten (still not final)
    const QJsonObject flushed = QJsonDocument::fromJson(readFile(writer.sidecarPath())).object();
    EXPECT_EQ(flushed.value("events").toArray().size(), 1);
    EXPECT_FALSE(flushed.value("complete").toBool());
    writer.finish(false);
  }
  const QStringList files = QDir(dir.path()).entryList(QDir::Files | QDir::Hidden);
  EXPECT_EQ(files, (QStringList{"run.csv", "run.json"}));
  const Recording recording = readRecording(csv);
  EXPECT_TRUE(recording.sidecar.summary.complete);
  EXPECT_FALSE(recording.sidecar.summary.endedNormally);

  // A sidecar that cannot be written (its directory is gone) is an error, not a silent loss.
  const QString gone = dir.filePath(QStringLiteral("missing/run.csv"));
  EXPECT_THROW(RecordingWriter(gone, testMetadata(1)), RecordingError);
}

TEST(RecordingWriter, RejectsInconsistentMetadataAndAppendAfterFinish) {
  QTemporaryDir dir;
  RunMetadata metadata = testMetadata(1);
  metadata.robotCount = 2;
  EXPECT_THROW(RecordingWriter(dir.filePath("a.csv"), metadata), RecordingError);
  RecordingWriter writer(dir.filePath("b.csv"), testMetadata(1));
  writer.finish(true);
  EXPECT_THROW(writer.append(patternRecord(0, 1)), RecordingError);
}

}  // namespace
}  // namespace handover::app
