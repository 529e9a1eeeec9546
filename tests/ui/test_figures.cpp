// Figures (ui/figures): from a real recorded R2H run, every recording kind renders to a non-empty
// PNG and PDF whose plotted time range and value ranges match the data (the whole run, the
// handover zoom around the release cue, the slip velocity with ±ψ_ω); from a real study report
// the sweep of a metric with its interval at each grid value; bad requests are refused with a
// message.
#include <QFile>
#include <QFontMetricsF>
#include <QImage>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "app/config/object_database.hpp"
#include "app/config/parameter_schema.hpp"
#include "app/config/scenario_file.hpp"
#include "app/headless/headless_runner.hpp"
#include "app/headless/recording_observer.hpp"
#include "app/headless/seed_batch.hpp"
#include "app/study/study_report.hpp"
#include "build_paths.hpp"
#include "scenario_files.hpp"
#include "ui/figures/figures.hpp"
#include "ui/model/signal_catalog.hpp"
#include "ui/plots/plot_style.hpp"

using namespace handover;
using namespace handover::ui;

class Figures : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void forcesSpanTheWholeRunAndItsForces();
  void handoverZoomsOnTheReleaseCue();
  void slipShowsOnlyTheSlipVelocityWithItsThreshold();
  void theStateBandNamesEveryStateWithRoomAndNoneBeyondIt();
  void sweepDrawsTheMetricAtEachGridValue();
  void aSweepOverTwoAxesDrawsItsPointsAsCategoriesBesideTheLegend();
  void badRequestsAreRefusedWithAMessage();

 private:
  std::unique_ptr<QTemporaryDir> dir_;
  QString csv_;
  QJsonObject studyReport_;
};

namespace {

// The [min, max] of a recorded signal of robot 0 between two times.
QCPRange recordedRange(const app::Recording& recording, SignalId id, double from, double to) {
  double lower = 1e300;  // (a QCPRange would swap an inverted start)
  double upper = -1e300;
  for (const app::TelemetryRecord& record : recording.records) {
    if (record.time < from || record.time > to) continue;
    const SignalInfo& info = signalInfo(id);
    const double v = info.read(record.robots[0]) * info.scale;
    if (!std::isfinite(v)) continue;
    lower = std::min(lower, v);
    upper = std::max(upper, v);
  }
  return QCPRange(lower, upper);
}

bool contains(const QCPRange& outer, const QCPRange& inner) {
  return outer.lower <= inner.lower + 1e-12 && outer.upper >= inner.upper - 1e-12;
}

// The PNG holds the figure at twice its size and more than a few pixels of `colour`.
void checkPng(const QString& path, const QSize& size, const QColor& colour) {
  const QImage image(path);
  QVERIFY2(!image.isNull(), qPrintable(path));
  QCOMPARE(image.size(), size * 2);
  int matching = 0;
  for (int y = 0; y < image.height(); y += 2) {
    for (int x = 0; x < image.width(); x += 2) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) +
              std::abs(c.blue() - colour.blue()) <
          30) {
        ++matching;
      }
    }
  }
  QVERIFY2(
      matching > 200,
      qPrintable(QStringLiteral("%1: %2 pixels of the graph's colour").arg(path).arg(matching)));
}

void checkPdf(const QString& path) {
  QFile file(path);
  QVERIFY(file.open(QIODevice::ReadOnly));
  const QByteArray bytes = file.readAll();
  QVERIFY(bytes.startsWith("%PDF"));
  QVERIFY2(bytes.size() > 10000, qPrintable(QString::number(bytes.size())));
}

// Exports the figure as <folder>/<name>.png and .pdf and checks both (the PNG at twice `size`
// with the graph's colour in it).
template <typename Figure>
void exportAndCheck(Figure& figure, const QTemporaryDir& folder, const QString& name,
                    const QSize& size, const QColor& colour) {
  const QString png = folder.filePath(name + QStringLiteral(".png"));
  const QString pdf = folder.filePath(name + QStringLiteral(".pdf"));
  QString error;
  QVERIFY2(figure.exportTo(png, &error), qPrintable(error));
  QVERIFY2(figure.exportTo(pdf, &error), qPrintable(error));
  checkPng(png, size, colour);
  checkPdf(pdf);
}

}  // namespace

void Figures::initTestCase() {
  dir_ = std::make_unique<QTemporaryDir>();
  QVERIFY(dir_->isValid());
  const QString resources = QString::fromUtf8(HANDOVER_RESOURCE_DIR);
  // A real run, recorded: the R2H from holding (the robot releases at about 12.1 s).
  const QString scenarioFile = app::testing::writeR2hFromHoldingScenario(dir_->path(), 13.0);
  QVERIFY(!scenarioFile.isEmpty());
  const auto objects = app::ObjectDatabase::load(resources + QStringLiteral("/objects.json"));
  const auto schema = app::ParameterSchema::load(resources + QStringLiteral("/parameters.json"));
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  csv_ = dir_->filePath(QStringLiteral("r2h.csv"));
  app::RecordingObserver observer(csv_, scenarioFile);
  const app::RunResult run = app::runScenarioOnce(app::loadScenario(scenarioFile, objects),
                                                  schema.defaults(), curves, &observer);
  QVERIFY(run.success);
  // A real study report: release_arm_time 0.5 (succeeds) and 3 (never releases), one seed each.
  const QString study = app::testing::writeArmTimeStudy(dir_->path(), 1, 13.0);
  QVERIFY(!study.isEmpty());
  const app::StudySpec spec = app::loadStudy(study, resources);
  studyReport_ = app::studyReport(spec, app::runStudy(spec, {1, 1}, 2, curves));
}

void Figures::forcesSpanTheWholeRunAndItsForces() {
  FigureOptions options;
  options.width = 1000;
  options.height = 600;
  RecordingFigure figure(FigureKind::Forces, csv_, options);
  const app::Recording& recording = figure.recording();
  TimePlots& plots = figure.plots();
  QCOMPARE(plots.timeRange().lower, recording.records.front().time);
  QCOMPARE(plots.timeRange().upper, recording.records.back().time);
  QVERIFY(plots.rowVisible(PlotRow::Forces));
  QVERIFY(plots.rowVisible(PlotRow::Torque));
  QVERIFY(!plots.rowVisible(PlotRow::Slip));
  QVERIFY(!plots.rowVisible(PlotRow::Servo));
  QVERIFY(plots.rowRect(PlotRow::Forces, 0)->rect().height() > 200);  // the space is theirs
  QCOMPARE(plots.rowRect(PlotRow::Slip, 0)->rect().height() <= 2, true);
  // The value axes hold every recorded sample of the run.
  const double from = recording.records.front().time;
  const double to = recording.records.back().time;
  const QCPRange grip = recordedRange(recording, SignalId::GripForce, from, to);
  QVERIFY(grip.upper > 3.0);  // the robot held the bottle
  QVERIFY(contains(plots.rowRect(PlotRow::Forces, 0)->axis(QCPAxis::atLeft)->range(), grip));
  const QCPRange torque = recordedRange(recording, SignalId::Torsion, from, to);
  QVERIFY(contains(plots.rowRect(PlotRow::Torque, 0)->axis(QCPAxis::atLeft)->range(), torque));
  exportAndCheck(figure, *dir_, QStringLiteral("forces"), QSize(1000, 600),
                 signalInfo(SignalId::GripForce).color);
}

void Figures::handoverZoomsOnTheReleaseCue() {
  RecordingFigure figure(FigureKind::Handover, csv_, FigureOptions{});
  const app::Recording& recording = figure.recording();
  double cue = std::nan("");
  for (const app::RecordedEvent& t : recording.transitions()) {
    if (t.to == "Release") {
      cue = t.time;
      break;
    }
  }
  QVERIFY(std::isfinite(cue));
  QCOMPARE(figure.from(), cue - 1.5);
  QCOMPARE(figure.to(), std::min(cue + 1.5, recording.records.back().time));
  QCOMPARE(figure.plots().timeRange().lower, figure.from());
  // The zoom's own data sets the value range: the release ramp from the holding grip.
  const QCPRange grip = recordedRange(recording, SignalId::GripForce, figure.from(), figure.to());
  const QCPRange axis = figure.plots().rowRect(PlotRow::Forces, 0)->axis(QCPAxis::atLeft)->range();
  QVERIFY(contains(axis, grip));
  QVERIFY(axis.upper < 2.0 * std::max(grip.upper, 1.0) + 1.0);  // not the whole run's range
  // Laid out at the figure's size, not at the widget's first one (a widget never shown gets no
  // resize event) before the export draws it: the state band, whose width decides which states
  // are named, spans the figure, and the τ_n row asks for the ticks its height has room for, not
  // a short row's two.
  QVERIFY2(figure.plots().bandRect(0)->width() > 0.8 * 1400,
           qPrintable(QString::number(figure.plots().bandRect(0)->width())));
  QVERIFY(
      figure.plots().rowRect(PlotRow::Torque, 0)->axis(QCPAxis::atLeft)->ticker()->tickCount() >=
      3);
  exportAndCheck(figure, *dir_, QStringLiteral("handover"), QSize(1400, 800),
                 signalInfo(SignalId::GripForce).color);
}

void Figures::slipShowsOnlyTheSlipVelocityWithItsThreshold() {
  RecordingFigure figure(FigureKind::Slip, csv_, FigureOptions{});
  TimePlots& plots = figure.plots();
  QVERIFY(plots.rowVisible(PlotRow::Slip));
  QVERIFY(!plots.rowVisible(PlotRow::Forces));
  QVERIFY(plots.thresholdVisible(ThresholdKind::SlipVelocity, 0));
  QCOMPARE(plots.thresholdValue(ThresholdKind::SlipVelocity, 0),
           figure.recording().parameters().slipVelocityThreshold);
  const QCPRange slip =
      recordedRange(figure.recording(), SignalId::SlipVelocity, figure.from(), figure.to());
  QVERIFY(contains(plots.rowRect(PlotRow::Slip, 0)->axis(QCPAxis::atLeft)->range(), slip));
  exportAndCheck(figure, *dir_, QStringLiteral("slip"), QSize(1400, 800),
                 signalInfo(SignalId::SlipVelocity).color);
}

void Figures::theStateBandNamesEveryStateWithRoomAndNoneBeyondIt() {
  // Narrow, so that the short states (Release) have no room and the middling ones only for
  // their state's name.
  FigureOptions options;
  options.width = 520;
  options.height = 400;
  RecordingFigure figure(FigureKind::Forces, csv_, options);
  TimePlots& plots = figure.plots();
  QCPAxisRect* band = plots.bandRect(0);
  QCPAxis* time = band->axis(QCPAxis::atBottom);
  // The states of robot 0 from the recording: each transition's target up to the next one.
  struct Span {
    double start, end;
    QString full, state;
  };
  std::vector<Span> spans;
  const app::Recording& recording = figure.recording();
  for (const app::RecordedEvent& t : recording.transitions()) {
    if (t.robot != 0) continue;
    if (spans.empty()) {  // the state the run began in
      spans.push_back({recording.records.front().time, t.time,
                       QString::fromStdString(t.machine + " " + t.from),
                       QString::fromStdString(t.from)});
    }
    spans.back().end = t.time;
    spans.push_back({t.time, recording.records.back().time,
                     QString::fromStdString(t.machine + " " + t.to), QString::fromStdString(t.to)});
  }
  QVERIFY(spans.size() >= 3);
  std::vector<QString> labels;
  const QFontMetricsF metrics(smallFont(7.5));
  for (int i = 0; i < plots.itemCount(); ++i) {
    auto* text = qobject_cast<QCPItemText*>(plots.item(i));
    if (text == nullptr || !text->visible() || text->clipAxisRect() != band) continue;
    const double at = text->position->coords().x();
    const auto span = std::find_if(spans.begin(), spans.end(),
                                   [&](const Span& s) { return s.start <= at && at <= s.end; });
    QVERIFY2(span != spans.end(), qPrintable(text->text()));
    QVERIFY2(text->text() == span->full || text->text() == span->state, qPrintable(text->text()));
    const double room = time->coordToPixel(span->end) - time->coordToPixel(span->start);
    QVERIFY2(metrics.horizontalAdvance(text->text()) <= room,
             qPrintable(QStringLiteral("%1 in %2 px").arg(text->text()).arg(room)));
    labels.push_back(text->text());
  }
  int named = 0;
  int short_ = 0;
  for (const Span& span : spans) {
    const double room = time->coordToPixel(span.end) - time->coordToPixel(span.start) - 6.0;
    const bool hasLabel = std::find(labels.begin(), labels.end(), span.full) != labels.end() ||
                          std::find(labels.begin(), labels.end(), span.state) != labels.end();
    if (metrics.horizontalAdvance(span.state) <= room) {
      QVERIFY2(hasLabel, qPrintable(QStringLiteral("%1 [%2, %3] s, %4 px")
                                        .arg(span.full)
                                        .arg(span.start)
                                        .arg(span.end)
                                        .arg(room)));
      ++named;
      if (metrics.horizontalAdvance(span.full) > room) ++short_;
    }
  }
  QVERIFY(named >= 2);
  std::printf("%d of %zu states named, %d by the state alone\n", named, spans.size(), short_);
}

// Two axes: the points are categories 0 … n−1, each with half a category of room either side
// (the last one's label inside the plot), and the legend in a row of its own above the data.
void Figures::aSweepOverTwoAxesDrawsItsPointsAsCategoriesBesideTheLegend() {
  QJsonArray points;
  for (int i = 0; i < 4; ++i) {
    points.append(QJsonObject{{QStringLiteral("point"), i},
                              {QStringLiteral("scenario"), QStringLiteral("r2r_object_C.json")},
                              {QStringLiteral("values"), QJsonObject{{QStringLiteral("a"), i / 2},
                                                                     {QStringLiteral("b"), i % 2}}},
                              {QStringLiteral("success_rate"), 0.25 * i},
                              {QStringLiteral("success_rate_ci95"), QJsonArray{0.2 * i, 0.3 * i}},
                              {QStringLiteral("metrics"), QJsonObject{}}});
  }
  const QJsonObject report{
      {QStringLiteral("report"), QStringLiteral("handover-studio study report")},
      {QStringLiteral("study"),
       QJsonObject{{QStringLiteral("name"), QStringLiteral("two axes")},
                   {QStringLiteral("axes"),
                    QJsonArray{QJsonObject{{QStringLiteral("keys"), QJsonArray{"a"}}},
                               QJsonObject{{QStringLiteral("keys"), QJsonArray{"b"}}}}}}},
      {QStringLiteral("points"), points}};
  SweepFigure figure(report, QStringLiteral("success_rate"), FigureOptions{});
  QCOMPARE(figure.plot().graph(0)->dataCount(), 4);
  QCOMPARE(figure.plot().xAxis->range().lower, -0.5);
  QCOMPARE(figure.plot().xAxis->range().upper, 3.5);
  QVERIFY(figure.plot().axisRect()->insetLayout()->elementCount() == 0);  // not over the data
  QVERIFY(figure.plot().plotLayout()->hasElement(1, 0));
  QCOMPARE(figure.plot().plotLayout()->element(1, 0), figure.plot().legend);
}

void Figures::sweepDrawsTheMetricAtEachGridValue() {
  SweepFigure figure(studyReport_, QStringLiteral("success_rate"), FigureOptions{});
  QCOMPARE(figure.series(), 1);
  QCPGraph* graph = figure.plot().graph(0);
  QCOMPARE(graph->dataCount(), 2);
  QCOMPARE(graph->data()->at(0)->key, 0.5);  // the grid's values on x
  QCOMPARE(graph->data()->at(1)->key, 3.0);
  QCOMPARE(graph->data()->at(0)->value, 1.0);  // 1 of 1
  QCOMPARE(graph->data()->at(1)->value, 0.0);  // 0 of 1
  QCOMPARE(figure.plot().xAxis->label(), QStringLiteral("fsm.release_arm_time"));
  QVERIFY(figure.plot().xAxis->range().contains(0.5) && figure.plot().xAxis->range().contains(3.0));
  QVERIFY(figure.plot().yAxis->range().contains(app::wilsonHigh(1, 1)));
  QVERIFY(figure.plot().yAxis->range().contains(app::wilsonLow(0, 1)));
  // A metric defined at the first point only (no release at the second).
  SweepFigure latency(studyReport_, QStringLiteral("r2h.release_latency_s"), FigureOptions{});
  QCOMPARE(latency.plot().graph(0)->dataCount(), 1);
  exportAndCheck(figure, *dir_, QStringLiteral("sweep"), QSize(1400, 800), QColor(31, 119, 180));
}

void Figures::badRequestsAreRefusedWithAMessage() {
  const auto command = [](const QStringList& arguments) {
    std::ostringstream out;
    std::ostringstream err;
    const int status = runFigureCommand(arguments, out, err);
    return std::make_pair(status, err.str());
  };
  const QString out = dir_->filePath(QStringLiteral("never.png"));
  auto [status, err] = command({QStringLiteral("--figure"), QStringLiteral("violin"),
                                QStringLiteral("--recording"), csv_, QStringLiteral("--out"), out});
  QCOMPARE(status, 2);
  QVERIFY2(err.find("allowed forces, handover, slip, sweep") != std::string::npos, err.c_str());
  std::tie(status, err) =
      command({QStringLiteral("--figure"), QStringLiteral("forces"), QStringLiteral("--recording"),
               dir_->filePath(QStringLiteral("none.csv")), QStringLiteral("--out"), out});
  QCOMPARE(status, 2);
  QVERIFY2(err.find("none.csv") != std::string::npos, err.c_str());
  std::tie(status, err) =
      command({QStringLiteral("--figure"), QStringLiteral("forces"), QStringLiteral("--recording"),
               csv_, QStringLiteral("--from"), QStringLiteral("9"), QStringLiteral("--to"),
               QStringLiteral("3"), QStringLiteral("--out"), out});
  QCOMPARE(status, 2);
  QVERIFY2(err.find("is empty") != std::string::npos, err.c_str());
  std::tie(status, err) =
      command({QStringLiteral("--figure"), QStringLiteral("forces"), QStringLiteral("--recording"),
               csv_, QStringLiteral("--out"), dir_->filePath(QStringLiteral("f.bmp"))});
  QCOMPARE(status, 2);
  QVERIFY2(err.find("allowed .png, .pdf, .svg") != std::string::npos, err.c_str());
  QVERIFY(!QFile::exists(out));
  try {
    SweepFigure(studyReport_, QStringLiteral("r2h.no_such"), FigureOptions{});
    QFAIL("an unknown metric was drawn");
  } catch (const FigureError& e) {
    QVERIFY2(std::string(e.what()).find("r2h.release_latency_s") != std::string::npos, e.what());
  }
  try {
    SweepFigure(QJsonObject{{QStringLiteral("runs"), 1}}, QStringLiteral("success_rate"),
                FigureOptions{});
    QFAIL("a non-report was drawn");
  } catch (const FigureError& e) {
    QVERIFY2(std::string(e.what()).find("not a study report") != std::string::npos, e.what());
  }
  // A command that works writes the file and names it.
  std::tie(status, err) =
      command({QStringLiteral("--figure"), QStringLiteral("slip"), QStringLiteral("--recording"),
               csv_, QStringLiteral("--size"), QStringLiteral("800x500"), QStringLiteral("--out"),
               dir_->filePath(QStringLiteral("slip.svg"))});
  QCOMPARE(status, 0);
  QVERIFY(QFileInfo(dir_->filePath(QStringLiteral("slip.svg"))).size() > 10000);
}

QTEST_MAIN(Figures)
#include "test_figures.moc"
