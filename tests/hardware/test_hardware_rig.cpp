// The hardware rig end to end on stand-in devices: hardware profiles validated with messages
// that name the key, --hardware refusing to start while a device does not answer (naming each),
// and the same RobotController as on the simulated world running in real time on a WSG peer and
// two SUNTouch peers (their answers in the recording: the gripper closing on the peer's object,
// fresh fingertip samples, no safe hold).
// And a whole R2H handover on devices whose answers come from the simulated world (world-peer):
// the same machine transitions as the same controller on the simulated world.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "allocation_counter.hpp"
#include "app/hardware/hardware_command.hpp"
#include "app/hardware/hardware_profile.hpp"
#include "app/hardware/hardware_rig.hpp"
#include "app/recording/recording_reader.hpp"
#include "app/vision/eye_in_hand.hpp"
#include "app/vision/object_targets.hpp"
#include "build_paths.hpp"
#include "drivers/camera/frame_folder.hpp"
#include "peer_process.hpp"
#include "rig_profile_support.hpp"
#include "scenario_runner_support.hpp"

namespace handover::app {
namespace {

using handover::testing::PeerProcess;
using handover::testing::profileJson;
using handover::testing::writeProfile;

void expectProfileError(QJsonObject json, const std::string& message) {
  try {
    parseHardwareProfile(json, QStringLiteral("rig.json"));
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
  }
}

QJsonObject withRobot(QJsonObject json, const char* section, const char* key, QJsonValue value) {
  QJsonArray robots = json["robots"].toArray();
  QJsonObject robot = robots[0].toObject();
  if (section == nullptr) {
    robot[key] = value;
  } else {
    QJsonObject part = robot[section].toObject();
    part[key] = value;
    robot[section] = part;
  }
  robots[0] = robot;
  json["robots"] = robots;
  return json;
}

TEST(HardwareProfile, TheShippedExampleLoads) {
  const HardwareProfile profile =
      loadHardwareProfile(QString::fromUtf8(HANDOVER_SOURCE_DIR) +
                          QStringLiteral("/resources/hardware/lab_r2h_iiwa.json"));
  ASSERT_EQ(profile.robots.size(), 1u);
  EXPECT_EQ(profile.task, "r2h");
  EXPECT_EQ(profile.robots[0].gripper.address, "192.168.1.20");
  EXPECT_DOUBLE_EQ(profile.robots[0].gripper.limits.maxForce, 20.0);
  EXPECT_TRUE(QFile::exists(QString::fromStdString(profile.robots[0].fingertips.calibrations[1])));
}

TEST(HardwareProfile, TheShippedH2rExampleNamesItsCameraAndTarget) {
  const HardwareProfile profile =
      loadHardwareProfile(QString::fromUtf8(HANDOVER_SOURCE_DIR) +
                          QStringLiteral("/resources/hardware/lab_h2r_iiwa_d435.json"));
  ASSERT_EQ(profile.robots.size(), 1u);
  const HardwareCameraProfile& camera = profile.robots[0].camera;
  EXPECT_EQ(camera.kind, "uvc");
  EXPECT_EQ(camera.depthDevice, "/dev/video2");
  EXPECT_TRUE(QFile::exists(QString::fromStdString(camera.calibration))) << camera.calibration;
  // A bare name is one of the build's target images.
  EXPECT_TRUE(QFile::exists(QString::fromStdString(camera.target))) << camera.target;
  // The rig loads them (the calibration file and the target image) without opening a device.
  EXPECT_NO_THROW(HardwareRigTask(profile, core::ControlParameters{}));
}

TEST(HardwareProfile, EveryMistakeIsNamedWithWhatIsAllowed) {
  const QJsonObject good = profileJson(1000, "/dev/ttyUSB0", "/dev/ttyUSB1");
  EXPECT_NO_THROW(parseHardwareProfile(good, QStringLiteral("rig.json")));
  QJsonObject json = good;
  json["task"] = "h2r";
  expectProfileError(json, "servos to its grasp by camera in task \"h2r\"");
  expectProfileError(
      withRobot(json, nullptr, "camera",
                QJsonObject{{"kind", "uvc"}, {"color_device", "/dev/video4"}, {"target", "a.hvt"}}),
      "robots[0].camera.calibration");
  expectProfileError(withRobot(json, nullptr, "camera", QJsonObject{{"kind", "kinect"}}),
                     "robots[0].camera.kind");
  // In r2h the robot starts holding: no servo, so no camera.
  expectProfileError(
      withRobot(good, nullptr, "camera",
                QJsonObject{{"kind", "folder"}, {"folder", "frames"}, {"target", "a.hvt"}}),
      "only robots[0] servos by camera, and only in \"h2r\" and as the r2r receiver");
  expectProfileError(withRobot(good, "gripper", "address", ""), "robots[0].gripper.address");
  QJsonObject limits =
      good["robots"].toArray()[0].toObject()["gripper"].toObject()["limits"].toObject();
  limits["max_force"] = 100.0;
  expectProfileError(withRobot(good, "gripper", "limits", limits), "max_force");
  expectProfileError(withRobot(good, "gripper", "model", "WSG-99"),
                     "is \"WSG-99\"; this build has: WSG-50, WSG-32");
  expectProfileError(withRobot(good, "arm", "kind", "iiwa-fri"),
                     "is \"iiwa-fri\"; this build has: simulated");
  expectProfileError(withRobot(good, "fingertips", "devices", QJsonArray{"/dev/ttyUSB0"}),
                     "needs 2 serial devices");
  expectProfileError(withRobot(good, nullptr, "gripers", QJsonObject{}), "gripers");
}

// The fingertips' silence limit (s) is the profile's, counted in ticks of the loop; out of its
// range it is named with what is allowed.
TEST(HardwareProfile, TheFingertipsSilenceLimitIsTheProfilesInTicksOfTheLoop) {
  const QJsonObject good = profileJson(1000, "/dev/ttyUSB0", "/dev/ttyUSB1");
  const HardwareProfile standard = parseHardwareProfile(good, QStringLiteral("rig.json"));
  EXPECT_DOUBLE_EQ(standard.robots[0].fingertips.silenceLimit, 0.01);
  EXPECT_EQ(rigControllerConfig(standard, 0, 500.0).staleTicks, 5);
  const HardwareProfile tolerant = parseHardwareProfile(
      withRobot(good, "fingertips", "silence_limit", 0.1), QStringLiteral("rig.json"));
  EXPECT_EQ(rigControllerConfig(tolerant, 0, 500.0).staleTicks, 50);
  EXPECT_EQ(rigControllerConfig(tolerant, 0, 1000.0).staleTicks, 100);
  expectProfileError(withRobot(good, "fingertips", "silence_limit", 5.0),
                     "robots[0].fingertips.silence_limit");
}

TEST(HardwareProfile, AMissingCalibrationFileIsNamedWhenTheRigIsBuilt) {
  HardwareProfile profile =
      parseHardwareProfile(profileJson(1000, "/dev/a", "/dev/b"), QStringLiteral("rig.json"));
  profile.robots[0].fingertips.calibrations[1] = "/nonexistent/right.cal";
  try {
    HardwareRigTask rig(profile, core::ControlParameters{});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("rig.json: robots[0].fingertips.calibrations[1]: /nonexistent/right.cal: "
                        "cannot open"),
              std::string::npos)
        << error.what();
  }
}

// The rig tests run the task on the wall clock beside other tests: a loaded machine misses loop
// deadlines, and the worker's watchdog (tested in test_worker) would hold the object for it. Here
// the devices and the controller are under test, so a hold must come from them alone.
const QString kTolerantLoop = QStringLiteral("1000000");
// And the emulated fingertip peers, starved of CPU there, may miss a few frames in a row: a
// silence of 0.2 s (the profile's default is 10 ms) is still a silent sensor, not a slow one.
const QString kTolerantSilence = QStringLiteral("0.2");

int runHardware(const QStringList& arguments, std::string& out, std::string& err) {
  std::ostringstream o, e;
  const int code = runHardwareCommand(
      arguments, QString::fromUtf8(HANDOVER_SOURCE_DIR) + QStringLiteral("/resources"), o, e);
  out = o.str();
  err = e.str();
  return code;
}

TEST(HardwareCommand, AbsentDevicesAreNamedAndTheTaskDoesNotStart) {
  std::uint16_t freePort = 0;
  {
    PeerProcess peer(handover::testing::buildWsgPeerBinary(), {});
    freePort = peer.port();
  }
  ASSERT_NE(freePort, 0);
  QTemporaryDir dir;
  const QString profile =
      writeProfile(dir, profileJson(freePort, "/dev/handover-absent-0", "/dev/handover-absent-1"));
  std::string out, err;
  EXPECT_EQ(runHardware({"--hardware", profile, "--connect-timeout", "1"}, out, err), 2);
  EXPECT_NE(err.find("the rig is not ready, the task does not start"), std::string::npos) << err;
  EXPECT_NE(err.find("robot 0 gripper WSG-50: WSG at 127.0.0.1:" + std::to_string(freePort) +
                     ": cannot connect"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("robot 0 fingertip 0 on /dev/handover-absent-0: fingertip sensor "
                     "/dev/handover-absent-0: cannot open (No such file or directory)"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("robot 0 fingertip 1 on /dev/handover-absent-1"), std::string::npos) << err;
}

TEST(HardwareCommand, TheControllerRunsOnTheDevicesAndRecordsWhatTheyAnswered) {
  PeerProcess gripper(handover::testing::buildWsgPeerBinary(), {"--object-width", "65"});
  PeerProcess left(handover::testing::buildSunTouchPeerBinary(), {});
  PeerProcess right(handover::testing::buildSunTouchPeerBinary(), {});
  ASSERT_NE(gripper.port(), 0);
  ASSERT_FALSE(left.device().empty());
  ASSERT_FALSE(right.device().empty());
  QTemporaryDir dir;
  const QString profile =
      writeProfile(dir, profileJson(gripper.port(), left.device(), right.device(), 1.5));
  const QString csv = dir.filePath(QStringLiteral("rig.csv"));
  std::string out, err;
  ASSERT_EQ(runHardware({"--headless", "--hardware", profile, "--record", csv, "--connect-timeout",
                         "20", "--deadline-miss-limit", kTolerantLoop, "--sensor-silence-limit",
                         kTolerantSilence},
                        out, err),
            0)
      << err << out;
  EXPECT_NE(
      out.find("robot 0 gripper WSG-50 at 127.0.0.1:" + std::to_string(gripper.port()) + ": ok"),
      std::string::npos)
      << out;
  const Recording recording = readRecording(csv);
  EXPECT_EQ(recording.metadata().task, "r2h");
  EXPECT_DOUBLE_EQ(recording.metadata().robots[0].gripperMaxForce, 20.0);
  ASSERT_GT(recording.records.size(), 100u);
  const RobotTelemetry& first = recording.records.front().robots[0];
  const RobotTelemetry& last = recording.records.back().robots[0];
  EXPECT_GT(last.sensorSequence, first.sensorSequence + 100);  // fingertip frames kept coming
  EXPECT_EQ(last.machine, static_cast<std::uint8_t>(MachineKind::R2H));
  // The force loop closed the WSG from its 80 mm toward the peer's 65 mm object.
  EXPECT_LT(last.gripperWidth, first.gripperWidth);
  EXPECT_LT(last.gripperWidth, 0.0700);
  for (const TelemetryRecord& record : recording.records) {
    ASSERT_EQ(record.robots[0].holdReason, 0) << "safe hold at " << record.time << " s";
    ASSERT_EQ(record.robots[0].sensorStatus, 0) << record.time;
  }
}

// A gripper that stops answering mid-run puts the controller in its safe hold (device fault):
// the grip reference is kept as it was — never opened — and the recording says why.
TEST(HardwareCommand, ALostGripperIsASafeHoldThatKeepsTheGrip) {
  PeerProcess gripper(handover::testing::buildWsgPeerBinary(),
                      {"--object-width", "65", "--silent-after", "60"});
  PeerProcess left(handover::testing::buildSunTouchPeerBinary(), {});
  PeerProcess right(handover::testing::buildSunTouchPeerBinary(), {});
  QTemporaryDir dir;
  const QString profile =
      writeProfile(dir, profileJson(gripper.port(), left.device(), right.device(), 2.0));
  const QString csv = dir.filePath(QStringLiteral("rig.csv"));
  std::string out, err;
  ASSERT_EQ(runHardware({"--hardware", profile, "--record", csv, "--connect-timeout", "20",
                         "--deadline-miss-limit", kTolerantLoop, "--sensor-silence-limit",
                         kTolerantSilence},
                        out, err),
            0)
      << err << out;
  EXPECT_NE(out.find("safe hold, robot 0: "), std::string::npos) << out;
  const Recording recording = readRecording(csv);
  // (With no load on the stand-in fingertips, slipping avoidance had lowered the reference to
  // its 0.5 N floor before the gripper went silent: that is the grip the hold keeps.)
  double kept = -1.0;
  for (const TelemetryRecord& record : recording.records) {
    const RobotTelemetry& robot = record.robots[0];
    if (robot.holdReason != static_cast<std::uint8_t>(HoldReason::DeviceFault)) continue;
    if (kept < 0.0) kept = robot.gripReference;
    EXPECT_TRUE(robot.faultHold);
    EXPECT_EQ(robot.gripMode, static_cast<std::uint8_t>(core::GripMode::Hold)) << record.time;
    ASSERT_DOUBLE_EQ(robot.gripReference, kept) << "the grip changed at " << record.time << " s";
  }
  EXPECT_GE(kept, 0.5) << "no device-fault hold in the recording, or the grip was let go";
}

// The tick of the hardware path allocates nothing: the controller reads the drivers' triple
// buffers and writes commands into them; the I/O is on the drivers' threads.
TEST(HardwareRig, TheTickAllocatesNothing) {
  PeerProcess gripper(handover::testing::buildWsgPeerBinary(), {});
  PeerProcess left(handover::testing::buildSunTouchPeerBinary(), {});
  PeerProcess right(handover::testing::buildSunTouchPeerBinary(), {});
  const HardwareProfile profile = parseHardwareProfile(
      profileJson(gripper.port(), left.device(), right.device()), QStringLiteral("rig.json"));
  HardwareRigTask rig(profile, core::ControlParameters{});
  ASSERT_TRUE(rig.connect(20.0).empty());
  TelemetryRecord record;
  TickContext context;
  const long before = handover::testing::allocationCountOnThisThread();
  for (int i = 0; i < 2000; ++i) {
    context.tick = static_cast<std::uint64_t>(i);
    rig.tick(context, record);
  }
  EXPECT_EQ(handover::testing::allocationCountOnThisThread(), before);
  EXPECT_GT(record.robots[0].sensorSequence, 0u);
}

// A linear fingertip calibration of full rank for the whole-handover test (the shipped examples
// tie t_x to f_y and t_y to f_x, which no taxel pattern can undo): forces ≈ 1 N/V and torques
// ≈ 4 mN·m/V per taxel, fixed pseudo-random coefficients.
QString writeFullRankCalibration(const QTemporaryDir& dir, const QString& name, unsigned seed) {
  std::ostringstream text;
  text << "handover-studio fingertip-calibration 1\nfinger " << name.toStdString()
       << "\nmodel linear\n";
  const char* rows[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};
  unsigned state = seed;
  for (int r = 0; r < 6; ++r) {
    text << "row " << rows[r];
    const double scale = r < 3 ? 1.0 : 0.004;
    for (int k = 0; k < 25; ++k) {
      state = state * 1664525u + 1013904223u;
      const double unit = static_cast<double>(state >> 8) / static_cast<double>(1u << 24);
      text << ' ' << (r == 2 ? 2.0 * (0.5 + unit) : scale * (2.0 * unit - 1.0));
    }
    text << " 0\n";
  }
  const QString path = dir.filePath(name + QStringLiteral(".cal"));
  QFile file(path);
  EXPECT_TRUE(file.open(QIODevice::WriteOnly));
  file.write(QByteArray::fromStdString(text.str()));
  return path;
}

std::vector<std::string> transitionsOf(const std::vector<RecordedEvent>& events) {
  std::vector<std::string> out;
  for (const RecordedEvent& e : events) {
    if (e.kind == RuntimeEvent::Kind::Transition)
      out.push_back(e.machine + ": " + e.from + " → " + e.to);
  }
  return out;
}

// The end-to-end rig test: the controller on a WSG and two SUNTouch fingertips whose
// answers come from the simulated world (world-peer: R2H of object A from holding, in real time)
// goes through the same machine transitions as the same controller on the simulated world.
TEST(HardwareRig, AWholeR2hHandoverOnDevicesDrivenByTheSimulatedWorld) {
  // The reference: the same scenario on the simulated world, in lockstep.
  const drivers::sim::ScenarioSpec spec = testing::r2hFromHoldingScenario(30.0);
  const testing::ScenarioRun reference = testing::runScenario(spec, testing::defaultParameters());
  std::vector<RecordedEvent> referenceEvents;
  double doneAt = -1.0;
  for (const RuntimeEvent& e : reference.events) {
    if (e.kind != RuntimeEvent::Kind::Transition) continue;
    referenceEvents.push_back(recordedTransition(e.transition, e.robot));
    if (referenceEvents.back().to == "End") doneAt = e.time;
  }
  const std::vector<std::string> expected = transitionsOf(referenceEvents);
  std::ostringstream simulated;
  for (const RecordedEvent& e : referenceEvents) {
    simulated << e.time << " " << e.machine << ": " << e.from << " -> " << e.to << "\n";
  }
  ASSERT_GT(doneAt, 0.0) << "the simulated R2H did not end:\n" << simulated.str();
  ASSERT_GE(expected.size(), 3u);

  QTemporaryDir dir;
  const QString left = writeFullRankCalibration(dir, QStringLiteral("left"), 7);
  const QString right = writeFullRankCalibration(dir, QStringLiteral("right"), 11);
  PeerProcess world(
      handover::testing::buildWorldPeerBinary(),
      {"--resources", HANDOVER_RESOURCE_DIR, "--scenario", "h2r_r2h_object_A.json",
       "--calibrations", left.toStdString(), right.toStdString(), "--initial-grip", "6"});
  ASSERT_NE(world.port(), 0);
  std::istringstream devices(world.device());
  std::string device0, device1;
  devices >> device0 >> device1;
  ASSERT_FALSE(device1.empty()) << world.device();

  // The rig as the world holds it: the arm at the world's grasp pose, the controller believing
  // the object database's friction (what the simulated controller believes too).
  const drivers::sim::SimWorld start(spec);
  const drivers::sim::PlanarPose pose = start.plant().gripper(0).pose;
  const RobotControllerConfig believed = simControllerConfig(spec, 0);
  QJsonObject json = profileJson(world.port(), device0, device1, doneAt + 2.0);
  QJsonArray robots = json["robots"].toArray();
  QJsonObject robot = robots[0].toObject();
  robot["fingertips"] = QJsonObject{
      {"kind", "suntouch"},
      {"devices", QJsonArray{QString::fromStdString(device0), QString::fromStdString(device1)}},
      {"calibrations", QJsonArray{left, right}}};
  robot["arm"] = QJsonObject{{"kind", "simulated"},
                             {"position", QJsonArray{pose.position.x(), pose.position.y()}},
                             {"angle", pose.angle}};
  robot["friction"] = QJsonObject{{"mu", believed.mu},
                                  {"delta", believed.delta},
                                  {"viscous_per_area", believed.viscousPerArea}};
  robot["object_width"] = believed.objectWidth;
  robot["initial_grip"] = 6.0;
  robots[0] = robot;
  json["robots"] = robots;
  const QString profile = writeProfile(dir, json);
  const QString csv = dir.filePath(QStringLiteral("world.csv"));
  std::string out, err;
  ASSERT_EQ(runHardware({"--headless", "--hardware", profile, "--record", csv, "--connect-timeout",
                         "20", "--deadline-miss-limit", kTolerantLoop, "--sensor-silence-limit",
                         kTolerantSilence},
                        out, err),
            0)
      << err << out;
  const Recording recording = readRecording(csv);
  const std::vector<std::string> got = transitionsOf(recording.events());
  std::ostringstream both;
  for (const std::string& t : expected) both << "  simulated: " << t << "\n";
  for (const std::string& t : got) both << "  rig:       " << t << "\n";
  EXPECT_EQ(got, expected) << both.str() << out;
  for (const TelemetryRecord& record : recording.records) {
    ASSERT_EQ(record.robots[0].holdReason, 0) << "safe hold at " << record.time << " s\n" << out;
  }
}

// An H2R rig whose eye-in-hand camera is a folder of recorded frames (the simulated camera's view
// of object A from the H2R start): the rig opens it and names it, its vision thread runs the
// pipeline on the frames, the servo moves the (simulated) arm while the outputs are fresh, and
// once the folder has ended they go stale: counted and shown, the arm stopped, no safe hold; the
// run's --record keeps the camera's frames in a folder a folder camera replays; the rig's tick
// allocates nothing with the camera on its path.
TEST(HardwareRig, AnH2rRigServosOnItsRecordedCamera) {
  const drivers::sim::ScenarioSpec spec = testing::shippedScenario("h2r_r2h_object_A.json");
  const drivers::sim::SimWorld start(spec);
  const drivers::sim::PlanarPose gripper = start.plant().gripper(0).pose;
  const drivers::sim::PlanarPose object = start.plant().objectPose();
  drivers::SimRgbdCamera camera(
      simulatedObject(spec.object.id, Eigen::Vector3d(spec.object.extent.x(),
                                                      spec.object.extent.y(), spec.object.width)),
      eyeInHandCameraConfig());
  const vpHomogeneousMatrix cMo = cameraFromObject(gripper, object, gripperFromCamera());
  QTemporaryDir dir;
  const std::string folder = dir.filePath(QStringLiteral("frames")).toStdString();
  {
    drivers::camera::FrameFolderWriter writer(folder);
    drivers::RgbdFrame frame;
    for (int k = 0; k < 12; ++k) {  // 0.4 s at 30 Hz
      camera.render(cMo, frame);
      frame.stamp = k / 30.0;
      frame.sequence = static_cast<std::uint32_t>(k);
      writer.append(frame);
    }
  }
  PeerProcess wsg(handover::testing::buildWsgPeerBinary(), {});
  PeerProcess left(handover::testing::buildSunTouchPeerBinary(), {});
  PeerProcess right(handover::testing::buildSunTouchPeerBinary(), {});
  ASSERT_NE(wsg.port(), 0);
  // Long enough for the folder to end on a loaded machine too (a frame through the pipeline under
  // ASan beside other tests can take ten times its 33 ms; the folder camera then goes on at once).
  QJsonObject json = profileJson(wsg.port(), left.device(), right.device(), 5.0);
  json["task"] = "h2r";
  QJsonArray robots = json["robots"].toArray();
  QJsonObject robot = robots[0].toObject();
  robot["arm"] = QJsonObject{{"kind", "simulated"},
                             {"position", QJsonArray{gripper.position.x(), gripper.position.y()}},
                             {"angle", gripper.angle}};
  robot["camera"] = QJsonObject{
      {"kind", "folder"},
      {"folder", QString::fromStdString(folder)},
      {"target", QString::fromStdString(targetImagePathFor(spec, HANDOVER_TARGET_DIR))}};
  robot.remove("initial_grip");
  robots[0] = robot;
  json["robots"] = robots;
  const QString profile = writeProfile(dir, json);

  // The tick allocates nothing with the camera on the path either (the frames and the pipeline
  // live on the vision thread): ticks until the servo has read camera outputs.
  {
    HardwareRigTask rig(loadHardwareProfile(profile), core::ControlParameters{});
    ASSERT_TRUE(rig.connect(20.0).empty());
    TelemetryRecord record;
    TickContext context;
    const long before = handover::testing::allocationCountOnThisThread();
    for (int i = 0; i < 15000 && record.robots[0].visionFrames < 3; ++i) {
      context.tick = static_cast<std::uint64_t>(i);
      rig.tick(context, record);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    EXPECT_EQ(handover::testing::allocationCountOnThisThread(), before);
    EXPECT_GE(record.robots[0].visionFrames, 3u) << "the tick read the camera's outputs";
  }

  // A folder that is not there is named, and nothing starts.
  QJsonObject absent = json;
  QJsonArray absentRobots = absent["robots"].toArray();
  QJsonObject absentRobot = absentRobots[0].toObject();
  QJsonObject absentCamera = absentRobot["camera"].toObject();
  absentCamera["folder"] = dir.filePath(QStringLiteral("no-frames"));
  absentRobot["camera"] = absentCamera;
  absentRobots[0] = absentRobot;
  absent["robots"] = absentRobots;
  QTemporaryDir other;
  std::string out, err;
  EXPECT_EQ(
      runHardware({"--hardware", writeProfile(other, absent), "--connect-timeout", "20"}, out, err),
      2);
  EXPECT_NE(err.find("robot 0 camera folder " +
                     dir.filePath(QStringLiteral("no-frames")).toStdString() + ": "),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("camera.cal: cannot open the camera calibration"), std::string::npos) << err;

  // Frames through another lens than the target's (focal length 10 % longer): refused by name.
  const std::string otherLens = dir.filePath(QStringLiteral("other-lens")).toStdString();
  std::filesystem::copy(folder, otherLens);
  drivers::camera::RgbdCalibration lens =
      drivers::camera::RgbdCalibration::load(otherLens + "/camera.cal");
  lens.color.fx *= 1.1;
  lens.depth = lens.color;
  std::ofstream(otherLens + "/camera.cal", std::ios::trunc) << lens.format();
  absentCamera["folder"] = QString::fromStdString(otherLens);
  absentRobot["camera"] = absentCamera;
  absentRobots[0] = absentRobot;
  absent["robots"] = absentRobots;
  EXPECT_EQ(
      runHardware({"--hardware", writeProfile(other, absent), "--connect-timeout", "20"}, out, err),
      2);
  EXPECT_NE(
      err.find("robot 0 camera folder " + otherLens + ": the target does not fit this camera"),
      std::string::npos)
      << err;

  const QString csv = dir.filePath(QStringLiteral("h2r.csv"));
  ASSERT_EQ(runHardware({"--headless", "--hardware", profile, "--record", csv, "--connect-timeout",
                         "20", "--deadline-miss-limit", kTolerantLoop, "--sensor-silence-limit",
                         kTolerantSilence},
                        out, err),
            0)
      << err << out;
  // Opened at connect (no frame taken before the task starts), played to its end during the run.
  EXPECT_NE(out.find("robot 0 camera folder " + folder + ": ok, 0 frames"), std::string::npos)
      << out;
  EXPECT_NE(out.find("robot 0 camera folder " + folder + ": disconnected, 12 frames, 0 dropped"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("the end of the recorded frames (12)"), std::string::npos) << out;
  // The run's camera frames were recorded beside it, and a folder camera plays them back.
  const std::string recordedFrames = dir.filePath(QStringLiteral("h2r.frames")).toStdString();
  // A frame the disk could not take in time is dropped (the writer never holds up the vision
  // thread), and counted: how many depends on the machine's load, that they add up does not.
  const std::string recordedLine = "frames recorded to " + recordedFrames + ": ";
  const std::size_t recordedAt = out.rfind(recordedLine);  // the summary after the run
  ASSERT_NE(recordedAt, std::string::npos) << out;
  unsigned written = 0, dropped = 0;
  ASSERT_EQ(std::sscanf(out.c_str() + recordedAt + recordedLine.size(), "%u written, %u dropped",
                        &written, &dropped),
            2)
      << out;
  EXPECT_EQ(written + dropped, 12u) << out;
  EXPECT_GE(written, 1u) << out;
  drivers::camera::FolderCamera replayed(recordedFrames, /*paced=*/false);
  EXPECT_EQ(replayed.frameCount(), written);
  drivers::RgbdFrame again;
  ASSERT_TRUE(replayed.grab(again)) << replayed.lastError();
  EXPECT_EQ(again.color.getWidth(), 640u);
  const Recording recording = readRecording(csv);
  ASSERT_FALSE(recording.records.empty());
  const RobotTelemetry& first = recording.records.front().robots[0];
  // While outputs are fresh the servo moves the arm; from the moment they went stale for good
  // (the folder has ended) the arm stops.
  std::uint32_t frames = 0;
  double movedWhileFresh = 0.0, staleSince = -1.0;
  for (const TelemetryRecord& record : recording.records) {
    const RobotTelemetry& r = record.robots[0];
    ASSERT_EQ(r.holdReason, 0) << "safe hold at " << record.time << " s";
    EXPECT_EQ(r.machine, static_cast<std::uint8_t>(MachineKind::H2R));
    frames = std::max(frames, r.visionFrames);
    if (r.visionFrames > 0 && !r.visionStale) {
      movedWhileFresh =
          std::max(movedWhileFresh, std::hypot(r.armPosition[0] - first.armPosition[0],
                                               r.armPosition[2] - first.armPosition[2]));
    }
    if (!r.visionStale) staleSince = -1.0;
    if (r.visionStale && staleSince < 0.0) staleSince = record.time;
  }
  ASSERT_GE(staleSince, 0.0) << "the folder ended: its outputs went stale";
  double settledX = NAN, settledZ = NAN;  // 0.3 s after they went stale for good
  for (const TelemetryRecord& record : recording.records) {
    if (std::isnan(settledX) && record.time >= staleSince + 0.3) {
      settledX = record.robots[0].armPosition[0];
      settledZ = record.robots[0].armPosition[2];
    }
  }
  EXPECT_GE(frames, 8u) << "the pipeline ran on the recorded frames";
  EXPECT_GT(movedWhileFresh, 1e-3) << "the servo moved the arm";
  const RobotTelemetry& last = recording.records.back().robots[0];
  EXPECT_TRUE(last.visionStale);
  EXPECT_GT(last.visionStaleTicks, 100u);
  ASSERT_FALSE(std::isnan(settledX)) << "stale from " << staleSince << " s";
  EXPECT_NEAR(last.armPosition[0], settledX, 2e-4) << "the arm stops without vision";
  EXPECT_NEAR(last.armPosition[2], settledZ, 2e-4);
}
}  // namespace
}  // namespace handover::app
