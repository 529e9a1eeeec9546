// Tuning in the window: the ψ_p slider reaches the worker (its echoed version) and moves the
// threshold line, an R2R run shows giver and receiver side by side, refusals come with the
// schema's message, parameter sets save, load back identical and compare, and parameters that
// are not live are locked while a task runs.
#include <QSlider>
#include <QTableWidget>
#include <QTest>
#include <cmath>
#include <cstring>

#include "ui/panels/parameter_panel.hpp"
#include "ui/plots/time_plots.hpp"
#include "window_test_support.hpp"

using namespace handover;
using namespace handover::ui;
using ui::testing::WindowFixture;

class WindowParameters : public QObject {
  Q_OBJECT

 private slots:
  void pullThresholdSliderReachesTheWorkerAndMovesItsLine();
  void robotToRobotRunShowsTwoRobotColumns();
  void outOfRangeAndBrokenRelationsAreRefusedWithAMessage();
  void savedParameterSetLoadsBackIdenticalAndCompares();
  void parametersThatAreNotLiveAreLockedWhileRunning();
};

namespace {

bool sameValues(const core::ControlParameters& a, const core::ControlParameters& b) {
  for (const core::ParameterBinding& binding : core::parameterBindings()) {
    if (a.*(binding.member) != b.*(binding.member)) return false;
  }
  return true;
}

}  // namespace

void WindowParameters::pullThresholdSliderReachesTheWorkerAndMovesItsLine() {
  WindowFixture f;
  MainWindow& w = f.open();
  QVERIFY(w.selectTaskAndObject("r2h", "A"));
  w.setSpeed(app::RunSpeed::Double);
  ui::testing::clickToolbar(w, QStringLiteral("start"));
  if (QTest::currentTestFailed()) return;
  QTRY_VERIFY_WITH_TIMEOUT(w.store().samples() > 100, ui::testing::kShortTimeoutMs);
  QCOMPARE(w.timePlots()->thresholdValue(ThresholdKind::Pull, 0), 0.6);
  QCOMPARE(w.controller().workerParameterVersion(), 0u);

  ParameterEditor* editor = w.thresholdStrip()->editor("fsm.pull_threshold");
  QVERIFY(editor != nullptr && editor->slider() != nullptr);
  QSlider* slider = editor->slider();
  // A drag: the value previews while the slider is down and is sent on release.
  const int target = editor->sliderPosition(1.5);
  slider->setSliderDown(true);
  slider->setSliderPosition(target);
  QCOMPARE(w.controller().publishedParameterVersion(), 0u);  // not yet: still dragging
  slider->setSliderDown(false);
  const double sent = editor->sliderValue(target);
  QVERIFY(std::abs(sent - 1.5) < 0.05);
  QCOMPARE(w.parameters().values().pullThreshold, sent);
  QCOMPARE(w.controller().publishedParameterVersion(), 1u);
  QTRY_COMPARE_WITH_TIMEOUT(w.controller().workerParameterVersion(), 1u,
                            ui::testing::kShortTimeoutMs);
  w.frame();
  QCOMPARE(w.timePlots()->thresholdValue(ThresholdKind::Pull, 0), sent);
  QVERIFY(w.timePlots()->thresholdVisible(ThresholdKind::Pull, 0));
  // The change is a marker and an entry: old → new.
  QTRY_VERIFY_WITH_TIMEOUT(
      [&] {
        for (const LogEntry& e : w.log().entries()) {
          if (e.kind == LogEntry::Kind::ParameterChange && e.parameterVersion == 1 &&
              e.text.contains(QStringLiteral("ψ_p: 0.6 → ")))
            return true;
        }
        return false;
      }(),
      ui::testing::kShortTimeoutMs);
  // The status bar and the panel show the echoed version (refreshed a few times a second).
  QTRY_VERIFY_WITH_TIMEOUT(w.statusText().contains(QStringLiteral("parameters v1")),
                           ui::testing::kShortTimeoutMs);
  QTRY_VERIFY_WITH_TIMEOUT(
      w.parameterPanel()->versionText().contains(QStringLiteral("worker runs v1 (sent v1)")),
      ui::testing::kShortTimeoutMs);
  // Records after the adoption carry the version.
  QTRY_VERIFY_WITH_TIMEOUT(w.store().latest().parameterVersion == 1u, ui::testing::kShortTimeoutMs);
  w.stopRun();
  QVERIFY(!w.controller().running());
}

void WindowParameters::robotToRobotRunShowsTwoRobotColumns() {
  WindowFixture f;
  MainWindow& w = f.open();
  QVERIFY(w.selectShippedScenario(QStringLiteral("r2r_object_C.json")));
  QCOMPARE(w.timePlots()->columns(), 2);
  // The giver shows ω_g and ϑ_g and its Eq. 17/18 thresholds; the receiver −ψ_p and ψ_ω.
  QVERIFY(w.timePlots()->graph(SignalId::VirtualAngle, 1) != nullptr);
  QVERIFY(w.timePlots()->graph(SignalId::VirtualAngle, 0) == nullptr);
  QCOMPARE(w.timePlots()->thresholdValue(ThresholdKind::PushBack, 0), -0.6);
  QCOMPARE(w.timePlots()->thresholdValue(ThresholdKind::VirtualAngle, 1), 0.087);
  w.setSpeed(app::RunSpeed::AsFastAsPossible);
  QVERIFY(w.startRun());
  QTRY_VERIFY_WITH_TIMEOUT(w.store().samples() > 200, ui::testing::kShortTimeoutMs);
  w.frame();
  for (int robot = 0; robot < 2; ++robot) {
    QCPGraph* grip = w.timePlots()->graph(SignalId::GripForce, robot);
    QVERIFY(grip != nullptr);
    QVERIFY(grip->dataCount() > 200);
    QVERIFY(w.timePlots()->bandRect(robot) != nullptr);
  }
  // The giver starts holding the box with ≈ 11 N (its own column).
  QVERIFY(w.store().latest().robots[1].gripForce > 5.0);
  w.stopRun();
}

void WindowParameters::outOfRangeAndBrokenRelationsAreRefusedWithAMessage() {
  WindowFixture f;
  MainWindow& w = f.open();
  ParameterEditor* pull = w.parameterPanel()->editor("fsm.pull_threshold");
  QVERIFY(pull != nullptr);
  // Typed into the spin box and confirmed with Enter, as a user would.
  pull->spinBox()->setFocus();
  pull->spinBox()->selectAll();
  QTest::keyClicks(pull->spinBox(), QStringLiteral("25"));
  QTest::keyClick(pull->spinBox(), Qt::Key_Return);
  QCOMPARE(w.parameters().values().pullThreshold, 0.6);
  const QString message = w.parameterPanel()->message();
  QVERIFY2(message.contains(QStringLiteral("fsm.pull_threshold")) &&
               message.contains(QStringLiteral("25")) &&
               message.contains(QStringLiteral("[0.05, 20]")),
           qPrintable(message));
  QCOMPARE(pull->spinBox()->value(), 0.6);  // the display goes back to the value in force

  // ν_s must stay below ν_w (Eqs. 14–15): 0.99 is in ν_s's range but not below ν_w = 0.98.
  ParameterEditor* share = w.thresholdStrip()->editor("fsm.share_ratio");
  QVERIFY(!share->enter(0.99));
  QCOMPARE(w.parameters().values().shareRatio, 0.5);
  QVERIFY2(
      w.thresholdStrip()->message().contains(QStringLiteral("must be below fsm.withdraw_ratio")),
      qPrintable(w.thresholdStrip()->message()));
  QVERIFY(share->enter(0.6));  // an accepted change clears the message
  QVERIFY(w.thresholdStrip()->message().isEmpty());
  // f_n,min < f_n,max.
  QVERIFY(w.parameterPanel()->editor("grip.max_force")->enter(5.0));
  QVERIFY(!w.parameterPanel()->editor("grip.min_force")->enter(6.0));
  QVERIFY(w.parameterPanel()->message().contains(QStringLiteral("grip.min_force")));
  // Changed values are marked; reset goes back to the default.
  QVERIFY(share->symbolLabel()->text().contains(QStringLiteral("•")));
  QVERIFY(share->resetButton()->isEnabled());
  QTest::mouseClick(share->resetButton(), Qt::LeftButton);
  QCOMPARE(w.parameters().values().shareRatio, 0.5);
  QVERIFY(!share->symbolLabel()->text().contains(QStringLiteral("•")));
}

void WindowParameters::savedParameterSetLoadsBackIdenticalAndCompares() {
  WindowFixture f;
  MainWindow& w = f.open();
  QVERIFY(w.parameters().set("fsm.pull_threshold", 0.85) == std::nullopt);
  QVERIFY(w.parameters().set("observer.gain", 3210.5) == std::nullopt);
  QVERIFY(w.parameters().set("motion.cue_duration", 0.123456789) == std::nullopt);
  const core::ControlParameters saved = w.parameters().values();
  const QString path = QDir(f.folder.path()).filePath(QStringLiteral("set.json"));
  w.parameterPanel()->saveTo(path);
  QVERIFY(w.parameterPanel()->message().contains(QStringLiteral("saved")));
  QVERIFY(w.parameters().resetAllToDefaults() == std::nullopt);
  QVERIFY(!sameValues(w.parameters().values(), saved));

  w.parameterPanel()->compareWith(path);
  auto* dialog = w.findChild<QDialog*>(QStringLiteral("compareDialog"));
  QVERIFY(dialog != nullptr);
  auto* table = dialog->findChild<QTableWidget*>(QStringLiteral("differences"));
  QCOMPARE(table->rowCount(), 3);
  dialog->close();

  w.parameterPanel()->loadFrom(path);
  QVERIFY(sameValues(w.parameters().values(), saved));
  QCOMPARE(w.parameterPanel()->editor("observer.gain")->spinBox()->value(), 3210.5);

  // A file with an unknown key or an out-of-range value changes nothing and says what is wrong.
  const QString bad = QDir(f.folder.path()).filePath(QStringLiteral("bad.json"));
  QFile file(bad);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write(
      "{\"schema\": \"handover-studio/parameter-set\", \"version\": 1, \"parameters\": "
      "{\"fsm.pull_threshold\": 0.7, \"fsm.psi_q\": 1}}");
  file.close();
  w.parameterPanel()->loadFrom(bad);
  QVERIFY(sameValues(w.parameters().values(), saved));
  QVERIFY2(w.parameterPanel()->message().contains(QStringLiteral("fsm.psi_q")) &&
               w.parameterPanel()->message().contains(bad),
           qPrintable(w.parameterPanel()->message()));
}

void WindowParameters::parametersThatAreNotLiveAreLockedWhileRunning() {
  WindowFixture f;
  MainWindow& w = f.open();
  QVERIFY(w.selectTaskAndObject("r2h", "A"));
  ParameterEditor* rate = w.parameterPanel()->editor("loop.rate");
  ParameterEditor* gain = w.parameterPanel()->editor("servo.gain");
  QVERIFY(rate->spinBox()->isEnabled());
  w.setSpeed(app::RunSpeed::Double);
  QVERIFY(w.startRun());
  QVERIFY(!rate->spinBox()->isEnabled());
  QVERIFY(!gain->spinBox()->isEnabled());
  QVERIFY(rate->spinBox()->toolTip().contains(QStringLiteral("not live")));
  const std::optional<QString> refusal = w.parameters().set("servo.gain", 2.0);
  QVERIFY(refusal.has_value());
  QVERIFY2(refusal->contains(QStringLiteral("servo.gain")), qPrintable(*refusal));
  QCOMPARE(w.parameters().values().servoGain, 1.0);
  // Live ones stay editable.
  QVERIFY(w.parameterPanel()->editor("fsm.lift_threshold")->spinBox()->isEnabled());
  w.stopRun();
  QVERIFY(rate->spinBox()->isEnabled());
  QVERIFY(w.parameters().set("servo.gain", 2.0) == std::nullopt);
}

QTEST_MAIN(WindowParameters)
#include "test_window_parameters.moc"
