// Run control in the window, asserted on the telemetry the window received: Hold keeps the grip
// and stops the arm until Resume; E-stop holds until Stop (Resume does nothing); closing the
// window mid-run leaves a complete recording that the reader opens, ending in the safe hold.
#include <QDir>
#include <QTest>
#include <cmath>

#include "app/recording/recording_reader.hpp"
#include "window_test_support.hpp"

using namespace handover;
using namespace handover::ui;
using ui::testing::WindowFixture;

class WindowControl : public QObject {
  Q_OBJECT

 private slots:
  void holdKeepsTheGripAndStopsTheArmUntilResume();
  void emergencyStopHoldsUntilStop();
  void closingMidRunLeavesACompleteRecording();
};

namespace {

constexpr std::uint8_t kR2h = 2;      // MachineKind::R2H
constexpr std::uint8_t kR2hWait = 1;  // R2hState::Wait

// R2H of object A from the robot holding it, at 2×: returns once the robot waits for the
// receiver, carrying the object alone.
bool startHoldingAlone(MainWindow& w) {
  if (!w.selectTaskAndObject("r2h", "A")) return false;
  w.setSpeed(app::RunSpeed::Double);
  ui::testing::clickToolbar(w, QStringLiteral("start"));
  if (QTest::currentTestFailed()) return false;
  return QTest::qWaitFor(
      [&] {
        const auto& r = w.store().latest().robots[0];
        return r.machine == kR2h && r.fsmState == kR2hWait;
      },
      ui::testing::kShortTimeoutMs);
}

// Values of a signal over [from, to] of the task's clock.
std::vector<double> valuesBetween(const SignalStore& store, SignalId id, double from, double to) {
  std::vector<double> out;
  const auto& series = store.series(id, 0);
  for (auto it = series->findBegin(from, false); it != series->constEnd() && it->key <= to; ++it) {
    out.push_back(it->value);
  }
  return out;
}

}  // namespace

void WindowControl::holdKeepsTheGripAndStopsTheArmUntilResume() {
  WindowFixture f;
  MainWindow& w = f.open();
  QVERIFY(startHoldingAlone(w));
  // Past the presentation's transient (the grip settles from its peak within ≈ 0.3 s), so that
  // the fingers' pads are not still relaxing from it when the hold begins.
  const double waiting = w.store().latestTime();
  QTRY_VERIFY_WITH_TIMEOUT(w.store().latestTime() > waiting + 0.6, ui::testing::kShortTimeoutMs);
  ui::testing::clickToolbar(w, QStringLiteral("hold"));
  if (QTest::currentTestFailed()) return;
  QCOMPARE(w.action(QStringLiteral("hold"))->text(), QStringLiteral("▶ Resume"));
  QTRY_VERIFY_WITH_TIMEOUT(w.store().latest().robots[0].holdReason ==
                               static_cast<std::uint8_t>(app::HoldReason::Operator),
                           ui::testing::kShortTimeoutMs);
  const double heldAt = w.store().latestTime();
  QTRY_VERIFY_WITH_TIMEOUT(w.store().latestTime() > heldAt + 1.5, ui::testing::kShortTimeoutMs);
  QVERIFY(w.statusText().contains(QStringLiteral("operator hold")));
  // Over 1.5 s of holding: the reference never drops below the one held when the hold began
  // (slip avoidance stays on: it may rise with the load and come back down to it), the gripper
  // never opens, the arm stays (after 50 ms to come to rest), the object stays in the hand.
  double holdBegan = heldAt;
  for (int i = 0; i < w.log().size(); ++i) {
    if (w.log().entry(i).kind == LogEntry::Kind::HoldEntered) holdBegan = w.log().entry(i).time;
  }
  QVERIFY(holdBegan <= heldAt);
  // The tick before the hold (half a period back: the store keeps each tick at its own time).
  const double reference = w.store().valueAt(SignalId::GripReference, 0, holdBegan - 0.001);
  for (double value : valuesBetween(w.store(), SignalId::GripReference, heldAt, heldAt + 1.5)) {
    QVERIFY2(value >= reference - 1e-9, qPrintable(QString::number(value)));
  }
  const double width = w.store().valueAt(SignalId::GripperWidth, 0, holdBegan - 0.001);
  for (double value : valuesBetween(w.store(), SignalId::GripperWidth, heldAt, heldAt + 1.5)) {
    QVERIFY(value <= width + 0.5);  // mm
  }
  for (const SignalId axis : {SignalId::ArmX, SignalId::ArmZ}) {
    const double rest = w.store().valueAt(axis, 0, heldAt + 0.05);
    for (double value : valuesBetween(w.store(), axis, heldAt + 0.05, heldAt + 1.5)) {
      QVERIFY2(std::abs(value - rest) < 2.0, qPrintable(QString::number(value - rest)));  // mm
    }
  }
  QVERIFY(!w.store().latest().dropped);
  QVERIFY(w.store().latest().robots[0].trueContact);
  // The hold is in the log and on the state band.
  bool logged = false;
  for (const LogEntry& e : w.log().entries()) {
    logged = logged || (e.kind == LogEntry::Kind::HoldEntered &&
                        e.text.contains(QStringLiteral("operator hold")));
  }
  QVERIFY(logged);
  QVERIFY(w.store().stateAt(0, heldAt + 1.0)->hold);

  ui::testing::clickToolbar(w, QStringLiteral("hold"));  // Resume
  QTRY_VERIFY_WITH_TIMEOUT(w.store().latest().robots[0].holdReason == 0,
                           ui::testing::kShortTimeoutMs);
  QCOMPARE(w.action(QStringLiteral("hold"))->text(), QStringLiteral("❚❚ Hold"));
  w.stopRun();
}

void WindowControl::emergencyStopHoldsUntilStop() {
  WindowFixture f;
  MainWindow& w = f.open();
  QVERIFY(startHoldingAlone(w));
  QVERIFY(w.action(QStringLiteral("estop"))->isEnabled());
  ui::testing::clickToolbar(w, QStringLiteral("estop"));
  if (QTest::currentTestFailed()) return;
  QTRY_VERIFY_WITH_TIMEOUT(w.store().latest().robots[0].holdReason ==
                               static_cast<std::uint8_t>(app::HoldReason::EmergencyStop),
                           ui::testing::kShortTimeoutMs);
  QVERIFY(!w.action(QStringLiteral("hold"))->isEnabled());  // nothing resumes
  QVERIFY(w.action(QStringLiteral("estop"))->isEnabled());  // always enabled while running
  w.toggleHold();                                           // a Resume attempt is ignored
  const double at = w.store().latestTime();
  QTRY_VERIFY_WITH_TIMEOUT(w.store().latestTime() > at + 1.0, ui::testing::kShortTimeoutMs);
  QCOMPARE(w.store().latest().robots[0].holdReason,
           static_cast<std::uint8_t>(app::HoldReason::EmergencyStop));
  QVERIFY(!w.store().latest().dropped);
  QVERIFY(w.controller().running());  // the task keeps ticking in the safe hold
  ui::testing::clickToolbar(w, QStringLiteral("stop"));
  QVERIFY(!w.controller().running());
  QCOMPARE(w.controller().state(), RunController::State::Finished);
  QVERIFY(w.action(QStringLiteral("start"))->isEnabled());
  QVERIFY(!w.action(QStringLiteral("estop"))->isEnabled());
}

void WindowControl::closingMidRunLeavesACompleteRecording() {
  WindowFixture f;
  MainWindow& w = f.open();
  w.setRecording(true);
  QVERIFY(startHoldingAlone(w));
  const std::uint64_t seen = w.store().samples();
  QVERIFY(seen > 0);
  QVERIFY(w.close());
  QVERIFY(!w.controller().running());
  const QStringList files = QDir(f.recordings()).entryList({QStringLiteral("*.csv")}, QDir::Files);
  QCOMPARE(files.size(), 1);
  const QString csv = QDir(f.recordings()).filePath(files.front());
  QVERIFY(QFileInfo::exists(app::sidecarPathFor(csv)));
  const app::Recording recording = app::readRecording(csv);
  QVERIFY(recording.sidecar.summary.complete);
  QVERIFY(!recording.truncated);
  QCOMPARE(recording.sidecar.summary.droppedRows, 0u);
  QVERIFY(recording.records.size() >= seen);
  QCOMPARE(recording.records.back().robots[0].holdReason,
           static_cast<std::uint8_t>(app::HoldReason::Operator));
  QVERIFY(!recording.records.back().dropped);
  QCOMPARE(recording.metadata().task, std::string("r2h"));
  // The window received the same ticks the recorder wrote.
  QCOMPARE(w.store().samples(), static_cast<std::uint64_t>(recording.records.size()));
}

QTEST_MAIN(WindowControl)
#include "test_window_control.moc"
