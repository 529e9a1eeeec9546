// Recordings, what-if tuning, comparison and seed batches in the window: an opened recording
// fills the plots, the band and the log as recorded with the sidecar's parameters; the timeline
// seeks and plays; moving ψ_z re-runs the replay in the background and its ghost transitions are
// those the headless `--replay … --set` reports; a second run overlays aligned at a transition;
// a batch of 4 seeds shows 4/4 with histograms of 4 samples and Cancel keeps the finished runs;
// truncated, CR LF and corrupt recordings are handled and the window stays usable.
#include <QComboBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QSlider>
#include <QTableWidget>
#include <QTest>
#include <cmath>
#include <sstream>

#include "app/headless/headless_runner.hpp"
#include "app/headless/replay_command.hpp"
#include "app/recording/recording_reader.hpp"
#include "ui/panels/batch_panel.hpp"
#include "ui/panels/compare_panel.hpp"
#include "ui/panels/parameter_editor.hpp"
#include "ui/panels/parameter_panel.hpp"
#include "ui/panels/timeline_bar.hpp"
#include "ui/panels/what_if_panel.hpp"
#include "ui/plots/time_plots.hpp"
#include "window_test_support.hpp"

using namespace handover;
using namespace handover::ui;
using ui::testing::WindowFixture;

class WindowRecordings : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void cleanupTestCase();
  void openedRecordingShowsTheRunAsRecorded();
  void timelineSeeksAndPlays();
  void liftThresholdSliderGhostEqualsTheHeadlessReplay();
  void aNewChangeCancelsTheReRunInProgress();
  void secondRecordingOverlaysAlignedAtATransition();
  void lastLiveRunOverlaysARecording();
  void crlfTruncatedAndCorruptRecordings();
  void batchOfFourSeedsAndCancel();

 private:
  std::unique_ptr<QTemporaryDir> dir_;
  QString csv_;
  QString resources_;
};

namespace {

bool sameValues(const core::ControlParameters& a, const core::ControlParameters& b) {
  for (const core::ParameterBinding& binding : core::parameterBindings()) {
    if (a.*(binding.member) != b.*(binding.member)) return false;
  }
  return true;
}

QString writeScenario(const QString& folder, const QString& name, const QString& shipped,
                      double duration) {
  QFile in(QString::fromUtf8(HANDOVER_RESOURCE_DIR) + QStringLiteral("/scenarios/") + shipped);
  if (!in.open(QIODevice::ReadOnly)) return {};
  QJsonObject root = QJsonDocument::fromJson(in.readAll()).object();
  root[QStringLiteral("duration")] = duration;
  const QString path = QDir(folder).filePath(name);
  QFile out(path);
  if (!out.open(QIODevice::WriteOnly)) return {};
  out.write(QJsonDocument(root).toJson());
  return path;
}

// Copies a recording (CSV + sidecar) under another name, the CSV transformed.
QString copyRecording(const QString& csv, const QString& folder, const QString& name,
                      const std::function<QByteArray(QByteArray)>& transform) {
  QFile in(csv);
  if (!in.open(QIODevice::ReadOnly)) return {};
  const QString target = QDir(folder).filePath(name);
  QFile out(target);
  if (!out.open(QIODevice::WriteOnly)) return {};
  out.write(transform(in.readAll()));
  out.close();
  const QString sidecar = QString(csv).replace(QStringLiteral(".csv"), QStringLiteral(".json"));
  const QString targetSidecar =
      QString(target).replace(QStringLiteral(".csv"), QStringLiteral(".json"));
  QFile::remove(targetSidecar);
  QFile::copy(sidecar, targetSidecar);
  return target;
}

// The time of a recording's first transition named "machine from → to" (NaN: none).
double firstTransitionTime(const app::Recording& recording, const QString& key) {
  for (const app::RecordedEvent& e : recording.transitions()) {
    if (QStringLiteral("%1 %2 → %3")
            .arg(QString::fromStdString(e.machine), QString::fromStdString(e.from),
                 QString::fromStdString(e.to)) == key) {
      return e.time;
    }
  }
  return NAN;
}

int transitionsIn(const EventLog& log) {
  int n = 0;
  for (const LogEntry& e : log.entries()) n += e.kind == LogEntry::Kind::Transition ? 1 : 0;
  return n;
}

}  // namespace

void WindowRecordings::initTestCase() {
  // One recording for the suite: the shipped H2R → R2H of object A, cut to 30 s (the R2H
  // release is at about 25.5 s), recorded by the headless runner.
  dir_ = std::make_unique<QTemporaryDir>();
  QVERIFY(dir_->isValid());
  resources_ = QString::fromUtf8(HANDOVER_RESOURCE_DIR);
  const QString scenario = writeScenario(dir_->path(), QStringLiteral("h2r_r2h_A_30s.json"),
                                         QStringLiteral("h2r_r2h_object_A.json"), 30.0);
  QVERIFY(!scenario.isEmpty());
  csv_ = dir_->filePath(QStringLiteral("run.csv"));
  std::ostringstream out;
  std::ostringstream err;
  const int status = app::runHeadless({QStringLiteral("--headless"), QStringLiteral("--scenario"),
                                       scenario, QStringLiteral("--record"), csv_},
                                      resources_, out, err);
  QVERIFY2(status == 0, err.str().c_str());
  QVERIFY(QFile::exists(csv_));
}

void WindowRecordings::cleanupTestCase() {
  dir_.reset();
}

void WindowRecordings::openedRecordingShowsTheRunAsRecorded() {
  const app::Recording recording = app::readRecording(csv_);
  WindowFixture f;
  MainWindow& w = f.open();
  QVERIFY(w.openRecording(csv_));
  QVERIFY(w.recordingOpen());
  QVERIFY(w.windowTitle().contains(QStringLiteral("recording run.csv")));
  QVERIFY(w.windowTitle().contains(QString::fromStdString(recording.metadata().scenarioName)));
  QVERIFY(w.timeline()->isVisibleTo(&w));
  QCOMPARE(w.findChild<QComboBox*>(QStringLiteral("source"))->currentIndex(), 1);
  // The sidecar's software version is shown with the scenario.
  QVERIFY(w.bannerText().contains(QString::fromStdString(recording.sidecar.softwareVersion)));

  // Every plot filled from the recording: one sample per row, the same values.
  const int rows = static_cast<int>(recording.records.size());
  QCOMPARE(w.store().series(SignalId::GripForce, 0)->size(), rows);
  QCOMPARE(w.store().latestTime(), recording.records.back().time);
  for (const int row : {0, rows / 3, rows - 1}) {
    const app::TelemetryRecord& r = recording.records[static_cast<std::size_t>(row)];
    QCOMPARE(w.store().valueAt(SignalId::GripForce, 0, r.time), r.robots[0].gripForce);
  }
  for (const SignalId id :
       {SignalId::GripForce, SignalId::Torsion, SignalId::SlipVelocity, SignalId::ServoError}) {
    QCPGraph* graph = w.timePlots()->graph(id, 0);
    QVERIFY(graph != nullptr);
    QCOMPARE(graph->dataCount(), rows);
  }
  // The state band as recorded: the spans of the recorded fsm_state column.
  const std::vector<StateSpan> expected = stateSpansOf(recording.records, 0);
  const auto& spans = w.store().states(0);
  QCOMPARE(static_cast<int>(spans.size()), static_cast<int>(expected.size()));
  for (std::size_t i = 0; i < expected.size(); ++i) {
    QCOMPARE(spans[i].start, expected[i].start);
    QCOMPARE(spans[i].state, expected[i].state);
    QCOMPARE(spans[i].machine, expected[i].machine);
  }
  // The log as recorded: every transition with its time, from → to and guard.
  const std::vector<app::RecordedEvent> transitions = recording.transitions();
  QCOMPARE(transitionsIn(w.log()), static_cast<int>(transitions.size()));
  QVERIFY(transitions.size() >= 9);
  int k = 0;
  for (const LogEntry& e : w.log().entries()) {
    if (e.kind != LogEntry::Kind::Transition) continue;
    const app::RecordedEvent& t = transitions[static_cast<std::size_t>(k++)];
    QCOMPARE(e.time, t.time);
    QCOMPARE(e.from, QString::fromStdString(t.from));
    QCOMPARE(e.to, QString::fromStdString(t.to));
    QCOMPARE(e.guard, QString::fromStdString(t.guard));
  }
  // The parameters shown are the sidecar's.
  QVERIFY(sameValues(w.parameters().values(), recording.parameters()));
  // The view shows the whole recording.
  QVERIFY(!w.timePlots()->following());
  QVERIFY(w.timePlots()->timeRange().lower <= recording.records.front().time + 1e-9);
  QVERIFY(w.timePlots()->timeRange().upper >= recording.records.back().time - 1e-9);
  w.frame();
  w.timePlots()->redrawNow();
  QVERIFY(w.timePlots()->markerCount(0) >= 9);
  const QString shot =
      QDir(QString::fromUtf8(HANDOVER_UI_ARTIFACTS)).filePath(QStringLiteral("recording_open.png"));
  QVERIFY(w.grab().save(shot));

  // Back to the simulated world: the scenario's columns, the timeline gone, live retention.
  w.closeRecording();
  QVERIFY(!w.recordingOpen());
  QVERIFY(!w.timeline()->isVisibleTo(&w));
  QVERIFY(w.store().empty());
  QCOMPARE(w.store().retention(), SignalStore::kLiveRetention);
}

void WindowRecordings::timelineSeeksAndPlays() {
  const app::Recording recording = app::readRecording(csv_);
  WindowFixture f;
  MainWindow& w = f.open();
  QVERIFY(w.openRecording(csv_));
  RecordingSession& session = w.recordingSession();
  // Seek back to 10 s with the slider: the plots and the log hold the run up to there.
  QSlider* slider = w.timeline()->slider();
  const double start = session.startTime();
  const double end = session.endTime();
  slider->setValue(static_cast<int>((10.0 - start) / (end - start) * slider->maximum()));
  QVERIFY(std::abs(session.playhead() - 10.0) < 0.01);
  QVERIFY(w.store().latestTime() <= session.playhead() + 1e-9);
  QVERIFY(w.store().latestTime() > session.playhead() - 0.01);
  for (const LogEntry& e : w.log().entries()) QVERIFY(e.time <= session.playhead() + 1e-9);
  int before = 0;
  for (const app::RecordedEvent& t : recording.transitions()) {
    before += t.time <= session.playhead() ? 1 : 0;
  }
  QCOMPARE(transitionsIn(w.log()), before);
  QCOMPARE(*w.timePlots()->cursorTime(), session.playhead());  // the cursor reads the playhead

  // Play at 20×: one second of wall time moves the playhead 20 s of task time (to the end here).
  w.timeline()->setSpeed(20.0);
  session.setSpeed(w.timeline()->speed());
  QCOMPARE(session.speed(), 20.0);
  QTest::mouseClick(w.timeline()->playButton(), Qt::LeftButton);
  QVERIFY(session.playing());
  QVERIFY(w.timePlots()->following());
  session.advance(0.5);
  QVERIFY(std::abs(session.playhead() - std::min(end, 20.0)) < 0.01);
  session.advance(1.0);
  QCOMPARE(session.playhead(), end);
  QVERIFY(!session.playing());  // stops at the end
  QCOMPARE(transitionsIn(w.log()), static_cast<int>(recording.transitions().size()));
  // Speeds outside 0.1×–50× are clamped.
  session.setSpeed(500.0);
  QCOMPARE(session.speed(), RecordingSession::kMaxSpeed);
  session.setSpeed(0.0);
  QCOMPARE(session.speed(), RecordingSession::kMinSpeed);
}

void WindowRecordings::liftThresholdSliderGhostEqualsTheHeadlessReplay() {
  WindowFixture f;
  MainWindow& w = f.open();
  QVERIFY(w.openRecording(csv_));
  ParameterEditor* editor = w.thresholdStrip()->editor("fsm.lift_threshold");
  QVERIFY(editor != nullptr && editor->slider() != nullptr);
  QSlider* slider = editor->slider();
  QSignalSpy finished(&w.recordingSession(), &RecordingSession::whatIfFinished);
  const int target = editor->sliderPosition(0.4);
  slider->setSliderDown(true);
  slider->setSliderPosition(target);
  slider->setSliderDown(false);
  const double value = w.parameters().values().liftThreshold;
  QVERIFY(std::abs(value - 0.4) < 0.05);
  QVERIFY(w.recordingSession().whatIfRunning());
  QTRY_VERIFY_WITH_TIMEOUT(!w.recordingSession().whatIfRunning(), ui::testing::kShortTimeoutMs);
  QVERIFY(finished.count() >= 1);
  const WhatIfResult* result = w.recordingSession().whatIf();
  QVERIFY(result != nullptr);
  QVERIFY(w.timePlots()->hasGhost());

  // The headless replay with the same value.
  const QString report = QDir(dir_->path()).filePath(QStringLiteral("lift.json"));
  std::ostringstream out;
  std::ostringstream err;
  const int status =
      app::runReplayCommand({QStringLiteral("--replay"), csv_, QStringLiteral("--set"),
                             QStringLiteral("fsm.lift_threshold=%1").arg(value, 0, 'g', 17),
                             QStringLiteral("--report"), report},
                            resources_, out, err);
  QVERIFY2(status == 0, err.str().c_str());
  QFile file(report);
  QVERIFY(file.open(QIODevice::ReadOnly));
  const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
  const QJsonArray transitions = json[QStringLiteral("transitions")].toArray();
  QCOMPARE(static_cast<int>(result->comparison.size()), static_cast<int>(transitions.size()));
  QCOMPARE(result->moved, json[QStringLiteral("moved")].toInt());
  QVERIFY(result->moved > 0);  // ψ_z 1 → 0.4 moves the R2H release
  for (int i = 0; i < transitions.size(); ++i) {
    const QJsonObject t = transitions[i].toObject();
    const app::TransitionComparison& c = result->comparison[static_cast<std::size_t>(i)];
    QCOMPARE(QString::fromLatin1(app::comparisonStatusName(c.status)),
             t[QStringLiteral("status")].toString());
    QCOMPARE(QString::fromStdString(c.to), t[QStringLiteral("to")].toString());
    if (t[QStringLiteral("replayed_time")].isDouble()) {
      QVERIFY(std::abs(c.replayedTime - t[QStringLiteral("replayed_time")].toDouble()) < 1e-9);
    }
  }
  // The ghost markers are the replayed transitions; the list shows every compared one.
  w.frame();
  w.timePlots()->redrawNow();
  QVERIFY(w.timePlots()->ghostMarkerCount(0) > 0);
  QCOMPARE(w.whatIfPanel()->table()->rowCount(), static_cast<int>(transitions.size()));
  QVERIFY(w.whatIfPanel()->summaryText().contains(QStringLiteral("fsm.lift_threshold")));
  const QString shot = QDir(QString::fromUtf8(HANDOVER_UI_ARTIFACTS))
                           .filePath(QStringLiteral("recording_what_if.png"));
  QVERIFY(w.grab().save(shot));

  // Back to the recorded value: no ghost.
  const double recorded = w.recordingSession().recording().parameters().liftThreshold;
  QVERIFY(!w.parameters().set("fsm.lift_threshold", recorded));
  QVERIFY(!w.timePlots()->hasGhost());
}

void WindowRecordings::aNewChangeCancelsTheReRunInProgress() {
  WindowFixture f;
  MainWindow& w = f.open();
  QVERIFY(w.openRecording(csv_));
  RecordingSession& session = w.recordingSession();
  // Several changes in a row, faster than a re-run: only the last one is answered, and the GUI
  // thread never waits (each request returns at once).
  QElapsedTimer timer;
  timer.start();
  for (const double psi : {0.5, 0.6, 0.7, 0.8, 0.9, 0.45}) {
    QVERIFY(!w.parameters().set("fsm.lift_threshold", psi));
  }
  QVERIFY(timer.elapsed() < 5000);  // safety net only: requests do not replay on this thread
  QTRY_VERIFY_WITH_TIMEOUT(!session.whatIfRunning(), ui::testing::kShortTimeoutMs);
  QVERIFY(session.whatIf() != nullptr);
  QVERIFY(session.whatIf()->description.contains(QStringLiteral("0.45")));
  // Every request but the last was cancelled or superseded: the result answers the last one.
  QCOMPARE(session.whatIf()->generation, session.requestGeneration());
}

void WindowRecordings::secondRecordingOverlaysAlignedAtATransition() {
  // A second recording of the same handover with another seed, overlaid aligned at the R2H
  // release.
  const QString scenario = writeScenario(dir_->path(), QStringLiteral("h2r_r2h_A_30s_seed2.json"),
                                         QStringLiteral("h2r_r2h_object_A.json"), 30.0);
  const QString second = dir_->filePath(QStringLiteral("second.csv"));
  std::ostringstream out;
  std::ostringstream err;
  QCOMPARE(app::runHeadless(
               {QStringLiteral("--headless"), QStringLiteral("--scenario"), scenario,
                QStringLiteral("--seed"), QStringLiteral("7"), QStringLiteral("--set"),
                QStringLiteral("fsm.pull_threshold=0.7"), QStringLiteral("--record"), second},
               resources_, out, err),
           0);
  WindowFixture f;
  MainWindow& w = f.open();
  QVERIFY(w.openRecording(csv_));
  QVERIFY(w.overlayRecording(second));
  QVERIFY(w.overlay() != nullptr);
  QVERIFY(w.timePlots()->overlayGraphCount() > 0);
  const QString key = w.comparePanel()->alignment();
  QVERIFY2(key.contains(QStringLiteral("Release")), qPrintable(key));
  // Aligned: the overlay's transition is drawn at this run's time of it.
  const app::Recording mine = app::readRecording(csv_);
  const app::Recording other = app::readRecording(second);
  const double tMine = firstTransitionTime(mine, key);
  const double tOther = firstTransitionTime(other, key);
  QVERIFY(std::isfinite(tMine) && std::isfinite(tOther));
  QVERIFY(std::abs(w.overlayOffset() - (tMine - tOther)) < 1e-9);
  QCPGraph* overlay = w.timePlots()->overlayGraph(SignalId::GripForce, 0);
  QVERIFY(overlay != nullptr);
  QVERIFY(std::abs(overlay->data()->constBegin()->key -
                   (other.records.front().time + w.overlayOffset())) < 1e-9);
  // The parameter differences are listed: ψ_p 0.6 here, 0.7 in the overlay.
  QTableWidget* differences = w.comparePanel()->differences();
  bool listed = false;
  for (int r = 0; r < differences->rowCount(); ++r) {
    listed = listed || differences->item(r, 0)->text() == QStringLiteral("fsm.pull_threshold");
  }
  QVERIFY(listed);
  // Another alignment, then none.
  const QStringList keys = [&] {
    QStringList k;
    for (int i = 0; i < w.comparePanel()->alignmentBox()->count(); ++i) {
      k << w.comparePanel()->alignmentBox()->itemText(i);
    }
    return k;
  }();
  QVERIFY(keys.size() > 1);
  QVERIFY(w.alignOverlayAt(keys.front()));
  QCOMPARE(w.comparePanel()->alignment(), keys.front());
  w.clearOverlay();
  QCOMPARE(w.timePlots()->overlayGraphCount(), 0);
}

void WindowRecordings::lastLiveRunOverlaysARecording() {
  WindowFixture f;
  MainWindow& w = f.open();
  QVERIFY(!w.overlayLastRun());  // none yet: refused with a message
  QVERIFY(w.bannerText().contains(QStringLiteral("No live run")));
  // A live R2H of A as fast as possible, stopped once the robot has released the bottle.
  QVERIFY(w.selectTaskAndObject("r2h", "A"));
  w.setSpeed(app::RunSpeed::AsFastAsPossible);
  QVERIFY(w.startRun());
  QTRY_VERIFY_WITH_TIMEOUT(
      ui::testing::logHas(w.log(), QStringLiteral("R2H"), QStringLiteral("Sharing"),
                          QStringLiteral("Release")),
      ui::testing::kRunTimeoutMs);
  w.stopRun();
  QVERIFY(!w.controller().running());
  // The recording (H2R then R2H) with the live run over it, aligned at the R2H release.
  QVERIFY(w.openRecording(csv_));
  QVERIFY(w.overlayLastRun());
  QVERIFY(w.overlay()->label.contains(QStringLiteral("last live run")));
  QCOMPARE(w.comparePanel()->alignment(), QStringLiteral("R2H Sharing → Release"));
  QVERIFY(w.timePlots()->overlayGraphCount() > 0);
  const std::optional<double> mine =
      transitionTime(w.overlay()->transitions, QStringLiteral("R2H Sharing → Release"));
  QVERIFY(mine.has_value());
  const double recorded = firstTransitionTime(w.recordingSession().recording(),
                                              QStringLiteral("R2H Sharing → Release"));
  QVERIFY(std::abs(w.overlayOffset() - (recorded - *mine)) < 1e-9);
  QVERIFY(w.comparePanel()->statusText().contains(QStringLiteral("aligned")));
}

void WindowRecordings::crlfTruncatedAndCorruptRecordings() {
  WindowFixture f;
  MainWindow& w = f.open();
  const int rows = static_cast<int>(app::readRecording(csv_).records.size());
  // Through a Windows tool: CR LF line ends read like any other.
  const QString crlf = copyRecording(csv_, dir_->path(), QStringLiteral("crlf.csv"),
                                     [](QByteArray text) { return text.replace("\n", "\r\n"); });
  QVERIFY(w.openRecording(crlf));
  QCOMPARE(w.store().series(SignalId::GripForce, 0)->size(), rows);

  // Cut mid-row (a crash): opens up to the last complete row, with a visible warning.
  const QString cut = copyRecording(csv_, dir_->path(), QStringLiteral("cut.csv"),
                                    [](QByteArray text) { return text.left(text.size() - 40); });
  QVERIFY(w.openRecording(cut));
  QCOMPARE(w.store().series(SignalId::GripForce, 0)->size(), rows - 1);
  QVERIFY2(w.bannerText().contains(QStringLiteral("trunc"), Qt::CaseInsensitive),
           qPrintable(w.bannerText()));

  // Corrupt: the reader's message (file and line), and nothing else changes.
  const QString corrupt =
      copyRecording(csv_, dir_->path(), QStringLiteral("corrupt.csv"), [](QByteArray text) {
        const int third = text.indexOf('\n', text.indexOf('\n', text.indexOf('\n') + 1) + 1);
        return text.left(third + 1) + QByteArray("1.0,abc,") + text.mid(third + 9);
      });
  const int before = w.store().series(SignalId::GripForce, 0)->size();
  const QString title = w.windowTitle();
  QVERIFY(!w.openRecording(corrupt));
  QVERIFY2(w.bannerText().contains(QStringLiteral("corrupt.csv")), qPrintable(w.bannerText()));
  QVERIFY2(w.bannerText().contains(QStringLiteral("line")), qPrintable(w.bannerText()));
  QCOMPARE(w.store().series(SignalId::GripForce, 0)->size(), before);
  QCOMPARE(w.windowTitle(), title);
  // The window stays usable: back to the simulated world and a short run starts.
  w.closeRecording();
  QVERIFY(!w.recordingOpen());
  QVERIFY(w.selectTaskAndObject("r2h", "A"));
  w.setSpeed(app::RunSpeed::AsFastAsPossible);
  QVERIFY(w.startRun());
  QTRY_VERIFY_WITH_TIMEOUT(w.store().samples() > 100, ui::testing::kShortTimeoutMs);
  w.stopRun();
  QVERIFY(!w.controller().running());
}

void WindowRecordings::batchOfFourSeedsAndCancel() {
  WindowFixture f;
  MainWindow& w = f.open();
  // R2H of A (the robot starts holding): a short run that succeeds.
  QVERIFY(w.selectTaskAndObject("r2h", "A"));
  BatchPanel* panel = w.batchPanel();
  panel->seedsBox()->setValue(4);
  panel->jobsBox()->setValue(2);
  QSignalSpy finished(&w.batch(), &BatchController::batchFinished);
  QTest::mouseClick(panel->runButton(), Qt::LeftButton);
  QVERIFY(w.batch().running());
  QVERIFY(!panel->runButton()->isEnabled());
  QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, ui::testing::kRunTimeoutMs);
  const app::SeedBatchResult* result = w.batch().result();
  QVERIFY(result != nullptr);
  QCOMPARE(static_cast<int>(result->runs.size()), 4);
  QCOMPARE(result->successes, 4);
  QVERIFY2(panel->summaryText().contains(QStringLiteral("4/4 successes")),
           qPrintable(panel->summaryText()));
  // The object kept: the grip never lagged the load, nothing slid (docs/safety.md).
  QVERIFY2(panel->summaryText().contains(QStringLiteral("grip under f_nLS past 50 ms in 0 run(s)")),
           qPrintable(panel->summaryText()));
  QCOMPARE(panel->progressBar()->value(), 4);
  // Histograms: every figure defined in every run has 4 samples.
  QVERIFY(!panel->metrics().isEmpty());
  for (const QString& key : panel->metrics()) {
    if (!key.contains(QStringLiteral("latency")) && !key.contains(QStringLiteral("grip"))) continue;
    panel->chooseMetric(key);
    QCOMPARE(panel->histogramSamples(), 4);
  }
  // Each run opens as a recording.
  QCOMPARE(panel->runsTable()->rowCount(), 4);
  for (int row = 0; row < 4; ++row) {
    QCOMPARE(panel->runsTable()->item(row, BatchPanel::kGripDeficitColumn)->text(),
             QStringLiteral("0.000"));
    QVERIFY(panel->runsTable()->item(row, BatchPanel::kSlideColumn)->text().toDouble() < 5.0);
  }
  const QString first = panel->runsTable()->item(0, BatchPanel::kRecordingColumn)->text();
  QVERIFY(QFile::exists(first));
  // The report saves as the headless JSON.
  const QString report = QDir(f.folder.path()).filePath(QStringLiteral("batch.json"));
  QVERIFY(!w.batch().saveReport(report));
  QFile file(report);
  QVERIFY(file.open(QIODevice::ReadOnly));
  const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
  QCOMPARE(json[QStringLiteral("runs")].toArray().size(), 4);
  QCOMPARE(json[QStringLiteral("summary")].toObject()[QStringLiteral("successes")].toInt(), 4);
  QVERIFY(w.openRecording(first));
  QVERIFY(w.recordingOpen());
  w.closeRecording();

  // Cancel during a batch of 6 with one job: it stops within one run and keeps the finished.
  panel->seedsBox()->setValue(6);
  panel->jobsBox()->setValue(1);
  QTest::mouseClick(panel->runButton(), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(w.batch().finished() >= 1, ui::testing::kRunTimeoutMs);
  QTest::mouseClick(panel->cancelButton(), Qt::LeftButton);
  const int atCancel = w.batch().finished();
  QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 2, ui::testing::kRunTimeoutMs);
  result = w.batch().result();
  QVERIFY(result != nullptr);
  QVERIFY(result->cancelled);
  QVERIFY(static_cast<int>(result->runs.size()) >= atCancel);
  // At most the run in progress finishes after Cancel (+1 for a finished run whose progress
  // was still on its way to the GUI thread when Cancel was pressed).
  QVERIFY(static_cast<int>(result->runs.size()) <= atCancel + 2);
  QVERIFY(static_cast<int>(result->runs.size()) < 6);
  QCOMPARE(panel->runsTable()->rowCount(), static_cast<int>(result->runs.size()));
  QVERIFY(panel->summaryText().contains(QStringLiteral("cancelled")));
}

QTEST_MAIN(WindowRecordings)
#include "test_window_recordings.moc"
