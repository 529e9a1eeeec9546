// The window's Hardware profile source on stand-in devices (a wsg-peer on loopback, two
// suntouch-peers on pseudo-terminals): a profile the loader refuses changes nothing; absent
// devices are named after Start and nothing runs; a rig whose devices answer runs in real time
// in the window — plots fed by the fingertips and the gripper, Hold honoured, the run recorded
// with the profile in its sidecar — and Simulated brings the scenarios back.
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QTest>

#include "app/recording/recording_reader.hpp"
#include "peer_process.hpp"
#include "rig_profile_support.hpp"
#include "window_test_support.hpp"

using namespace handover;
using namespace handover::ui;
using handover::testing::PeerProcess;
using ui::testing::WindowFixture;

class WindowHardware : public QObject {
  Q_OBJECT

 private slots:
  void aRefusedProfileChangesNothing();
  void absentDevicesAreNamedAndNothingRuns();
  void stopCancelsConnectingAtOnce();
  void aRigRunsInTheWindowAndIsRecorded();
};

namespace {

constexpr std::uint8_t kR2h = 2;  // MachineKind::R2H

MainWindow& openWindow(WindowFixture& f, double connectTimeout) {
  MainWindowOptions options = f.options();
  options.connectTimeout = connectTimeout;
  f.window = std::make_unique<MainWindow>(options);
  f.window->resize(1600, 1000);
  f.window->show();
  return *f.window;
}

int sourceIndex(MainWindow& w) {
  return w.findChild<QComboBox*>(QStringLiteral("source"))->currentIndex();
}

bool logContains(const EventLog& log, const QString& text) {
  for (const LogEntry& e : log.entries()) {
    if (e.text.contains(text)) return true;
  }
  return false;
}

}  // namespace

void WindowHardware::aRefusedProfileChangesNothing() {
  WindowFixture f;
  MainWindow& w = openWindow(f, 5.0);
  const QString title = w.windowTitle();
  QTemporaryDir dir;
  QJsonObject json = handover::testing::profileJson(1000, "/dev/a", "/dev/b");
  QJsonArray robots = json["robots"].toArray();
  QJsonObject robot = robots[0].toObject();
  QJsonObject gripper = robot["gripper"].toObject();
  gripper["limits"] = QJsonObject{{"max_width", 0.11}, {"max_speed", 0.2}, {"max_force", 100.0}};
  robot["gripper"] = gripper;
  robots[0] = robot;
  json["robots"] = robots;
  const QString path = handover::testing::writeProfile(dir, json);
  QVERIFY(!w.openHardwareProfile(path));
  QVERIFY2(w.bannerText().contains(QStringLiteral("max_force")), qPrintable(w.bannerText()));
  QCOMPARE(w.hardwareProfile(), nullptr);
  QCOMPARE(sourceIndex(w), 0);
  QCOMPARE(w.windowTitle(), title);
  QVERIFY(w.findChild<QComboBox*>(QStringLiteral("scenario"))->isEnabled());
}

void WindowHardware::absentDevicesAreNamedAndNothingRuns() {
  std::uint16_t freePort = 0;
  {
    PeerProcess peer(handover::testing::buildWsgPeerBinary(), {});
    freePort = peer.port();
  }
  QVERIFY(freePort != 0);
  WindowFixture f;
  MainWindow& w = openWindow(f, 0.5);
  QTemporaryDir dir;
  const QString path = handover::testing::writeProfile(
      dir,
      handover::testing::profileJson(freePort, "/dev/handover-absent-0", "/dev/handover-absent-1"));
  QVERIFY(w.openHardwareProfile(path));
  QCOMPARE(sourceIndex(w), 2);
  QVERIFY(w.windowTitle().contains(QStringLiteral("test rig (hardware)")));
  // The scenario choosers belong to the simulated world; the speed is the devices' (real time).
  QVERIFY(!w.findChild<QComboBox*>(QStringLiteral("scenario"))->isEnabled());
  QVERIFY(!w.findChild<QComboBox*>(QStringLiteral("task"))->isEnabled());
  QVERIFY(!w.findChild<QComboBox*>(QStringLiteral("speed"))->isEnabled());

  ui::testing::clickToolbar(w, QStringLiteral("start"));
  QVERIFY(w.controller().connecting());
  QVERIFY(!w.action(QStringLiteral("start"))->isEnabled());  // no second start while connecting
  QVERIFY(w.action(QStringLiteral("stop"))->isEnabled());
  QVERIFY(
      QTest::qWaitFor([&] { return !w.controller().connecting(); }, ui::testing::kShortTimeoutMs));
  QCOMPARE(w.controller().state(), RunController::State::Idle);
  QCOMPARE(w.controller().run(), nullptr);
  const QString banner = w.bannerText();
  QVERIFY2(banner.contains(QStringLiteral("the task does not start")), qPrintable(banner));
  QVERIFY2(
      banner.contains(QStringLiteral("robot 0 gripper WSG-50: WSG at 127.0.0.1:%1").arg(freePort)),
      qPrintable(banner));
  QVERIFY2(banner.contains(QStringLiteral("robot 0 fingertip 1 on /dev/handover-absent-1")),
           qPrintable(banner));
  QVERIFY(logContains(w.log(), QStringLiteral("robot 0 fingertip 0 on /dev/handover-absent-0")));
  QVERIFY(w.action(QStringLiteral("start"))->isEnabled());  // fix the rig, try again
  QCOMPARE(sourceIndex(w), 2);

  // Simulated: the scenarios again.
  ui::testing::chooseInCombo(w, QStringLiteral("source"), 0);
  QCOMPARE(w.hardwareProfile(), nullptr);
  QCOMPARE(sourceIndex(w), 0);
  QVERIFY(w.findChild<QComboBox*>(QStringLiteral("scenario"))->isEnabled());
  QVERIFY(!w.windowTitle().contains(QStringLiteral("hardware")));
}

// Devices that never answer and a connect timeout of ten minutes: Stop ends the wait at once (the
// wait below is far shorter than the timeout), nothing starts, the log says so.
void WindowHardware::stopCancelsConnectingAtOnce() {
  WindowFixture f;
  MainWindow& w = openWindow(f, 600.0);
  QTemporaryDir dir;
  const QString path = handover::testing::writeProfile(
      dir, handover::testing::profileJson(1, "/dev/handover-absent-0", "/dev/handover-absent-1"));
  QVERIFY(w.openHardwareProfile(path));
  ui::testing::clickToolbar(w, QStringLiteral("start"));
  QVERIFY(w.controller().connecting());
  ui::testing::clickToolbar(w, QStringLiteral("stop"));
  QVERIFY(
      QTest::qWaitFor([&] { return !w.controller().connecting(); }, ui::testing::kShortTimeoutMs));
  QCOMPARE(w.controller().state(), RunController::State::Idle);
  QCOMPARE(w.controller().run(), nullptr);
  QVERIFY(logContains(w.log(), QStringLiteral("connecting cancelled by the operator")));
}

void WindowHardware::aRigRunsInTheWindowAndIsRecorded() {
  PeerProcess gripper(handover::testing::buildWsgPeerBinary(), {"--object-width", "65"});
  PeerProcess left(handover::testing::buildSunTouchPeerBinary(), {});
  PeerProcess right(handover::testing::buildSunTouchPeerBinary(), {});
  QVERIFY(gripper.port() != 0);
  QVERIFY(!left.device().empty() && !right.device().empty());
  WindowFixture f;
  MainWindow& w = openWindow(f, 20.0);
  QTemporaryDir dir;
  const QString path = handover::testing::writeProfile(
      dir, handover::testing::profileJson(gripper.port(), left.device(), right.device(), 60.0));
  QVERIFY(w.openHardwareProfile(path));
  w.setRecording(true);
  ui::testing::clickToolbar(w, QStringLiteral("start"));
  QVERIFY(QTest::qWaitFor([&] { return w.controller().running(); }, ui::testing::kShortTimeoutMs));
  QCOMPARE(w.controller().speed(), app::RunSpeed::RealTime);
  QVERIFY(w.controller().run()->onHardware());
  QVERIFY(logContains(
      w.log(), QStringLiteral("robot 0 gripper WSG-50 at 127.0.0.1:%1: ok").arg(gripper.port())));
  QVERIFY(logContains(w.log(), QStringLiteral("hardware rig")));

  // Content, not time: 300 ticks' records in the window, the fingertips' samples coming.
  QVERIFY(QTest::qWaitFor([&] { return w.store().latest().tick >= 300; },
                          ui::testing::kShortTimeoutMs));
  const std::uint32_t firstSequence = w.store().latest().robots[0].sensorSequence;
  QVERIFY(QTest::qWaitFor(
      [&] { return w.store().latest().robots[0].sensorSequence > firstSequence + 50; },
      ui::testing::kShortTimeoutMs));
  const app::RobotTelemetry& robot = w.store().latest().robots[0];
  QCOMPARE(robot.machine, kR2h);
  // No hold from the devices (a loaded machine may miss loop deadlines: that hold is the
  // worker's watchdog, tested on its own).
  QVERIFY(robot.holdReason == 0 ||
          robot.holdReason == static_cast<std::uint8_t>(app::HoldReason::DeadlineMisses));
  QVERIFY(robot.gripperWidth > 0.0 && robot.gripperWidth < 0.11);  // the WSG's own opening

  ui::testing::clickToolbar(w, QStringLiteral("hold"));
  QVERIFY(QTest::qWaitFor(
      [&] {
        return w.store().latest().robots[0].holdReason ==
               static_cast<std::uint8_t>(app::HoldReason::Operator);
      },
      ui::testing::kShortTimeoutMs));
  ui::testing::clickToolbar(w, QStringLiteral("stop"));
  QVERIFY(QTest::qWaitFor([&] { return !w.controller().running(); }, ui::testing::kShortTimeoutMs));
  const QString csv = w.controller().recordingPath();
  QVERIFY(QFileInfo::exists(csv));
  const app::Recording recording = app::readRecording(csv);
  QCOMPARE(recording.metadata().scenarioName, std::string("test rig"));
  QCOMPARE(recording.metadata().task, std::string("r2h"));
  QCOMPARE(recording.metadata().robots[0].gripperMaxForce, 20.0);
  QVERIFY(recording.records.size() > 300u);
  QCOMPARE(recording.records.back().robots[0].holdReason,
           static_cast<std::uint8_t>(app::HoldReason::Operator));
}

QTEST_MAIN(WindowHardware)
#include "test_window_hardware.moc"
