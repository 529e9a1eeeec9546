// The whole product in one run: from the toolbar, H2R then R2H of object A as fast as possible.
// The event log and the state band go through the paper's sequence (§4.2) to R2H End, every
// plot has data in both phases, the limit-surface and camera views and the loop health show the
// run, the score is logged; a screenshot of the window mid-run is kept as a test artefact.
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFontMetricsF>
#include <QTest>
#include <cmath>

#include "ui/panels/camera_view.hpp"
#include "ui/panels/cursor_readout.hpp"
#include "ui/panels/event_log_view.hpp"
#include "ui/panels/loop_health_panel.hpp"
#include "ui/plots/limit_surface_plot.hpp"
#include "ui/plots/time_plots.hpp"
#include "window_test_support.hpp"

using namespace handover;
using namespace handover::ui;
using ui::testing::WindowFixture;

class WindowRun : public QObject {
  Q_OBJECT

 private slots:
  void objectAHandoverFromTheToolbarGoesThroughThePapersSequence();
};

namespace {

// The transitions of the shipped object A scenario (paper §4.2): H2R, then R2H with a share,
// a withdrawal without a pull, a second share and the pull up.
const QStringList kPaperSequence{
    QStringLiteral("H2R Init → Grasp"),       QStringLiteral("H2R Grasp → MoveBack"),
    QStringLiteral("H2R MoveBack → Holding"), QStringLiteral("R2H Init → Wait"),
    QStringLiteral("R2H Wait → Sharing"),     QStringLiteral("R2H Sharing → Wait"),
    QStringLiteral("R2H Wait → Sharing"),     QStringLiteral("R2H Sharing → Release"),
    QStringLiteral("R2H Release → End")};

// Points of a graph within [from, to] with a finite value.
int finitePointsIn(const QCPGraph* graph, double from, double to) {
  int count = 0;
  const auto data = graph->data();
  for (auto it = data->findBegin(from, false); it != data->constEnd() && it->key <= to; ++it) {
    if (std::isfinite(it->value)) ++count;
  }
  return count;
}

double transitionTime(const EventLog& log, const QString& summary) {
  for (const LogEntry& e : log.entries()) {
    if (e.kind == LogEntry::Kind::Transition && e.summary() == summary) return e.time;
  }
  return std::nan("");
}

}  // namespace

void WindowRun::objectAHandoverFromTheToolbarGoesThroughThePapersSequence() {
  WindowFixture f;
  MainWindow& w = f.open();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  QCOMPARE(w.selection().label, QStringLiteral("h2r_r2h_object_A"));
  auto* speed = w.findChild<QComboBox*>(QStringLiteral("speed"));
  ui::testing::chooseInCombo(w, QStringLiteral("speed"),
                             speed->findText(QStringLiteral("As fast as possible")));
  ui::testing::clickToolbar(w, QStringLiteral("start"));
  if (QTest::currentTestFailed()) return;
  QVERIFY(w.controller().running());
  QCOMPARE(w.controller().speed(), app::RunSpeed::AsFastAsPossible);

  // Mid-run (the robot presents the bottle and waits for the receiver): the screenshot.
  QTRY_VERIFY_WITH_TIMEOUT(ui::testing::logHas(w.log(), QStringLiteral("R2H"),
                                               QStringLiteral("Wait"), QStringLiteral("Sharing")),
                           ui::testing::kRunTimeoutMs);
  w.frame();
  const QString shot = QDir(QString::fromUtf8(HANDOVER_UI_ARTIFACTS))
                           .filePath(QStringLiteral("main_window_mid_run.png"));
  QVERIFY(w.grab().save(shot));

  QTRY_VERIFY_WITH_TIMEOUT(ui::testing::logHas(w.log(), QStringLiteral("R2H"),
                                               QStringLiteral("Release"), QStringLiteral("End")),
                           ui::testing::kRunTimeoutMs);
  // The run goes on to its duration, then ends by itself.
  QTRY_VERIFY_WITH_TIMEOUT(w.controller().state() == RunController::State::Finished,
                           ui::testing::kRunTimeoutMs);
  w.frame();
  QCOMPARE(ui::testing::transitions(w.log()), kPaperSequence);

  // The state band: each machine's states in the paper's order.
  QStringList band;
  for (const StateSpan& span : w.store().states(0)) {
    const QString name =
        QStringLiteral("%1 %2").arg(QString::fromUtf8(app::machineKindName(span.machine)),
                                    QString::fromUtf8(machineStateName(span.machine, span.state)));
    if (band.isEmpty() || band.back() != name) band << name;
  }
  QCOMPARE(band, (QStringList{QStringLiteral("H2R Init"), QStringLiteral("H2R Grasp"),
                              QStringLiteral("H2R MoveBack"), QStringLiteral("H2R Holding"),
                              QStringLiteral("R2H Init"), QStringLiteral("R2H Wait"),
                              QStringLiteral("R2H Sharing"), QStringLiteral("R2H Wait"),
                              QStringLiteral("R2H Sharing"), QStringLiteral("R2H Release"),
                              QStringLiteral("R2H End")}));

  // Every plot has data in both phases.
  const double h2rEnd = transitionTime(w.log(), QStringLiteral("H2R MoveBack → Holding"));
  const double r2hStart = transitionTime(w.log(), QStringLiteral("R2H Init → Wait"));
  const double r2hEnd = transitionTime(w.log(), QStringLiteral("R2H Release → End"));
  QVERIFY(h2rEnd > 0.0 && r2hStart > h2rEnd && r2hEnd > r2hStart);
  int graphs = 0;
  for (const SignalInfo& info : signalTable()) {
    QCPGraph* graph = w.timePlots()->graph(info.id, 0);
    if (graph == nullptr) continue;
    ++graphs;
    QVERIFY2(finitePointsIn(graph, 0.0, h2rEnd) > 100, info.symbol);
    QVERIFY2(finitePointsIn(graph, r2hStart, r2hEnd) > 100, info.symbol);
  }
  QCOMPARE(graphs, 9);  // f_n, f_n,ref, f_nLS, f_t, f_pull, f_z^w, τ_n, ω, ‖e‖
  // Every value axis's tick labels have a label's height of room each, the short rows (‖e‖)
  // included — as drawn in this window, not in a test-sized plot.
  w.timePlots()->replot(QCustomPlot::rpImmediateRefresh);
  int axes = 0;
  for (QCPAxisRect* rect : w.timePlots()->axisRects()) {
    for (QCPAxis* axis : rect->axes(QCPAxis::atLeft | QCPAxis::atRight)) {
      if (!axis->visible() || !axis->tickLabels()) continue;
      ++axes;
      const double labelHeight = QFontMetricsF(axis->tickLabelFont()).height();
      const QVector<double> ticks = axis->tickVector();
      for (int i = 1; i < ticks.size(); ++i) {
        const double gap =
            std::abs(axis->coordToPixel(ticks[i]) - axis->coordToPixel(ticks[i - 1]));
        QVERIFY2(gap >= labelHeight,
                 qPrintable(QStringLiteral("%1: ticks %2 and %3 are %4 px apart")
                                .arg(axis->label())
                                .arg(ticks[i - 1])
                                .arg(ticks[i])
                                .arg(gap)));
      }
    }
  }
  QVERIFY(axes >= 4);  // force, τ_n, ω, ‖e‖
  // The R2H thresholds appeared once f_z,i^w was captured (≈ −2.8 N for the full bottle).
  QVERIFY(w.timePlots()->thresholdVisible(ThresholdKind::ShareLevel, 0));
  const double share = w.timePlots()->thresholdValue(ThresholdKind::ShareLevel, 0);
  QVERIFY2(share < -1.0 && share > -2.0, qPrintable(QString::number(share)));

  // The views showed the run: the camera's frames with tracked features, the LS caption.
  QVERIFY(w.cameraView()->frameSequence() > 0);
  QVERIFY(w.limitSurfacePlot()->caption(0, 0).contains(QStringLiteral("finger 0")));
  QVERIFY(w.loopHealthPanel()->text().contains(QStringLiteral("lockstep")));
  QVERIFY(w.loopHealthPanel()->text().contains(QStringLiteral("0 telemetry, 0 events")));

  // The docs/method.md §8 score of both phases, in the log.
  QStringList score;
  for (const LogEntry& e : w.log().entries()) {
    if (e.text.contains(QStringLiteral("succeeded")) || e.text.contains(QStringLiteral("failed"))) {
      score << e.text;
    }
  }
  QCOMPARE(score.size(), 2);
  QVERIFY2(score[0].startsWith(QStringLiteral("H2R succeeded")), qPrintable(score[0]));
  QVERIFY2(score[1].startsWith(QStringLiteral("R2H succeeded")), qPrintable(score[1]));

  // Clicking a log entry pauses the view with the cursor at its time; the readout follows.
  const int row = [&] {
    for (int i = 0; i < w.log().size(); ++i) {
      if (w.log().entry(i).summary() == QStringLiteral("R2H Sharing → Release")) return i;
    }
    return -1;
  }();
  QVERIFY(row >= 0);
  auto* view = w.eventLogView();
  view->scrollTo(w.log().index(row, 0));
  const QRect cell = view->visualRect(w.log().index(row, 0));
  QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, cell.center());
  QVERIFY(!w.timePlots()->following());
  QVERIFY(w.timePlots()->cursorTime().has_value());
  QCOMPARE(*w.timePlots()->cursorTime(), w.log().entry(row).time);
  QVERIFY(w.cursorReadout()->heading().contains(QStringLiteral("cursor")));
  QCOMPARE(w.cursorReadout()->stateText(0), QStringLiteral("R2H Release"));
  w.frame();
  QVERIFY(w.timePlots()->markerCount(0) >= 3);  // the R2H transitions around the release
  const QString shotEnd = QDir(QString::fromUtf8(HANDOVER_UI_ARTIFACTS))
                              .filePath(QStringLiteral("main_window_end.png"));
  QVERIFY(w.grab().save(shotEnd));
  // The other bottom tabs as a user brings them up, each a screenshot of the whole window.
  for (const char* dock : {"parameterDock", "healthDock", "cursorDock"}) {
    auto* widget = w.findChild<QDockWidget*>(QString::fromLatin1(dock));
    QVERIFY(widget != nullptr);
    widget->raise();
    QApplication::processEvents();
    QVERIFY(w.grab().save(
        QDir(QString::fromUtf8(HANDOVER_UI_ARTIFACTS))
            .filePath(QStringLiteral("main_window_%1.png").arg(QString::fromLatin1(dock)))));
  }
}

QTEST_MAIN(WindowRun)
#include "test_window_run.moc"
