// Opening recordings with the timeline and the what-if re-runs, and the compare overlay
// (recordings_workflow.hpp).
#include "ui/window/recordings_workflow.hpp"

#include <QAction>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMimeData>
#include <QToolBar>
#include <QUrl>
#include <algorithm>
#include <cmath>

#include "app/recording/recording_format.hpp"
#include "app/runtime/machine_kind.hpp"
#include "ui/main_window.hpp"
#include "ui/model/parameter_set.hpp"
#include "ui/model/recording_session.hpp"
#include "ui/model/run_controller.hpp"
#include "ui/panels/camera_view.hpp"
#include "ui/panels/compare_panel.hpp"
#include "ui/panels/cursor_readout.hpp"
#include "ui/panels/timeline_bar.hpp"
#include "ui/panels/what_if_panel.hpp"
#include "ui/plots/limit_surface_plot.hpp"
#include "ui/plots/time_plots.hpp"
#include "ui/window/hardware_workflow.hpp"
#include "ui/window/run_control.hpp"
#include "ui/window/run_status.hpp"
#include "ui/window/scenario_choice.hpp"
#include "ui/window/window_parts.hpp"
#include "ui/window/window_settings.hpp"
#include "ui/window/window_widgets.hpp"

namespace handover::ui {
namespace {

bool isRecordingFile(const QString& path) {
  return path.endsWith(QStringLiteral(".csv"), Qt::CaseInsensitive);
}

}  // namespace

RecordingsWorkflow::RecordingsWorkflow(WindowParts& parts) : parts_(parts) {}

void RecordingsWorkflow::buildStudies() {
  buildOpenAction();
  buildTimeline();
  MainWindow& window = parts_.window;
  TimePlots* plots = parts_.plots;
  whatIf_ = new WhatIfPanel(&window);
  compare_ = new ComparePanel(&window);
  whatIfDock_ = addPanelDock(window, whatIf_, QStringLiteral("What-if"),
                             QStringLiteral("whatIfDock"), Qt::BottomDockWidgetArea);
  compareDock_ = addPanelDock(window, compare_, QStringLiteral("Compare"),
                              QStringLiteral("compareDock"), Qt::BottomDockWidgetArea);
  connect(whatIf_, &WhatIfPanel::transitionActivated, this, [this, plots](double t) {
    parts_.run->setViewPaused(true);
    plots->centreOn(t);
    plots->setCursorTime(t);
  });

  connect(compare_, &ComparePanel::openRecordingRequested, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        &parts_.window, QStringLiteral("Overlay a recording"), parts_.settings->recordFolder(),
        QStringLiteral("Recordings (*.csv)"));
    if (!path.isEmpty()) overlayRecording(path);
  });
  connect(compare_, &ComparePanel::lastRunRequested, this, &RecordingsWorkflow::overlayLastRun);
  connect(compare_, &ComparePanel::alignmentChosen, this, &RecordingsWorkflow::alignOverlayAt);
  connect(compare_, &ComparePanel::clearRequested, this, &RecordingsWorkflow::clearOverlay);
  connect(&parts_.controller, &RunController::stateChanged, this, [this] {
    if (parts_.controller.state() == RunController::State::Finished &&
        !parts_.controller.running()) {
      takeLiveRunSnapshot();
    }
  });
}

void RecordingsWorkflow::buildOpenAction() {
  openRecordingAction_ = new QAction(QStringLiteral("Open recording…"), &parts_.window);
  openRecordingAction_->setObjectName(QStringLiteral("openRecording"));
  openRecordingAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  openRecordingAction_->setStatusTip(
      QStringLiteral("Open a recorded run (CSV + sidecar): replay it, tune on it, compare"));
  openRecordingAction_->setToolTip(QStringLiteral("%1 (%2)").arg(
      openRecordingAction_->statusTip(),
      openRecordingAction_->shortcut().toString(QKeySequence::NativeText)));
  parts_.window.addAction(openRecordingAction_);
  connect(openRecordingAction_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        &parts_.window, QStringLiteral("Open recording"), parts_.settings->recordFolder(),
        QStringLiteral("Recordings (*.csv)"));
    if (!path.isEmpty()) openRecording(path);
  });
}

void RecordingsWorkflow::buildTimeline() {
  MainWindow& window = parts_.window;
  RecordingSession* session = &parts_.session;
  timeline_ = new TimelineBar(&window);
  timelineBar_ = new QToolBar(QStringLiteral("Timeline"), &window);
  timelineBar_->setObjectName(QStringLiteral("timelineToolBar"));
  timelineBar_->setMovable(false);
  timelineBar_->addWidget(timeline_);
  window.addToolBar(Qt::BottomToolBarArea, timelineBar_);
  timelineBar_->setVisible(false);
  connect(timeline_, &TimelineBar::playToggled, this, [this, session](bool playing) {
    if (playing) {
      parts_.plots->setFollowing(true);  // the view scrolls with the playhead
      parts_.run->actions().pauseView->setChecked(false);
      playClock_.restart();
    }
    session->setPlaying(playing);
  });
  connect(timeline_, &TimelineBar::seekRequested, session, &RecordingSession::seek);
  connect(timeline_, &TimelineBar::speedChosen, session, &RecordingSession::setSpeed);
  connect(timeline_, &TimelineBar::closeRequested, this, &RecordingsWorkflow::closeRecording);
  connect(session, &RecordingSession::playheadMoved, this, &RecordingsWorkflow::onPlayhead);
  connect(session, &RecordingSession::playingChanged, timeline_, &TimelineBar::setPlaying);
  connect(session, &RecordingSession::closed, this, [this] {
    timelineBar_->setVisible(false);
    parts_.store.setRetention(SignalStore::kLiveRetention);
    parts_.plots->clearGhost();
    whatIf_->showIdle(QStringLiteral("No recording open."));
    parts_.scenarios->showCurrentSource();
  });
  connect(session, &RecordingSession::whatIfStarted, this,
          [this] { whatIf_->showRunning(QStringLiteral("the changed parameters")); });
  connect(session, &RecordingSession::whatIfFinished, this, &RecordingsWorkflow::onWhatIfFinished);
  connect(&parts_.parameters, &ParameterSet::changed, this,
          &RecordingsWorkflow::onParametersChangedForWhatIf);
}

// --- recordings ------------------------------------------------------------------------

bool RecordingsWorkflow::openRecording(const QString& csvPath) {
  RecordingSession& session = parts_.session;
  TimePlots* plots = parts_.plots;
  if (parts_.controller.running() || parts_.controller.connecting()) {
    parts_.status->showBanner(
        QStringLiteral("Stop the run before opening a recording (%1)").arg(csvPath), true);
    return false;
  }
  // The reader's verdict first: a file it refuses changes nothing.
  if (const std::optional<QString> error = session.open(csvPath)) {
    parts_.status->showBanner(*error, true);
    return false;
  }
  parts_.hardware->forget();  // a recording is the source now
  const app::Recording& recording = session.recording();
  const app::RunMetadata& meta = recording.metadata();
  const int robots = std::clamp(meta.robotCount, 1, app::kMaxRobots);
  const RecordedColumns columns = recordedColumns(meta);
  plots->configure(columns.machines, columns.titles);
  forgetOverlay();
  parts_.limitSurface->configure(
      robots, std::make_shared<const core::LimitSurfaceCurves>(meta.parameters.pressureExponent));
  parts_.cursor->configure(robots);
  parts_.camera->setNoCamera(QStringLiteral("A recording keeps no camera images"));

  // The recording's parameters in the panel (not a what-if: that starts with the next change).
  loadingRecording_ = true;
  const std::optional<QString> refused = parts_.parameters.setAll(
      recording.parameters(), QStringLiteral("the recording %1").arg(csvPath));
  loadingRecording_ = false;
  plots->setParameters(parts_.parameters.values());

  const QString software = QString::fromStdString(recording.sidecar.softwareVersion);
  const QString source =
      QStringLiteral("%1 · %2 (%3, object %4) · software %5")
          .arg(QFileInfo(csvPath).fileName(), QString::fromStdString(meta.scenarioName),
               QString::fromStdString(meta.task), QString::fromStdString(meta.object),
               software.isEmpty() ? QStringLiteral("?") : software);
  parts_.window.setWindowTitle(
      QStringLiteral("Handover Studio — %1 (recording %2)")
          .arg(QString::fromStdString(meta.scenarioName), QFileInfo(csvPath).fileName()));
  timeline_->setRange(session.startTime(), session.endTime());
  timeline_->setPlayhead(session.playhead());
  timeline_->setPlaying(false);
  timeline_->setSource(source);
  timelineBar_->setVisible(true);
  parts_.scenarios->showSource(1);
  plots->showRange(session.startTime(), session.endTime());
  parts_.run->actions().pauseView->setChecked(true);
  whatIf_->showIdle(QStringLiteral("Recording %1: move any parameter to replay it with the "
                                   "changed set (drawn hatched under the recorded states).")
                        .arg(QFileInfo(csvPath).fileName()));

  QStringList notes;
  notes << QStringLiteral("Recording %1: %2 rows, %3 s.")
               .arg(source)
               .arg(recording.records.size())
               .arg(session.endTime() - session.startTime(), 0, 'f', 2);
  if (recording.truncated) {
    notes << QStringLiteral(
                 "Warning: truncated recording, shown up to its last complete row (line "
                 "%1 was cut off).")
                 .arg(recording.truncatedLine - 1);
  }
  for (const std::string& w : recording.warnings) notes << QString::fromStdString(w);
  if (refused) notes << QStringLiteral("Its parameters were not all loaded: %1").arg(*refused);
  const bool warn = recording.truncated || !recording.warnings.empty() || refused.has_value();
  parts_.status->showBanner(notes.join(QStringLiteral(" ")), warn);
  return true;
}

void RecordingsWorkflow::closeRecording() {
  if (!parts_.session.isOpen()) return;
  // Closes the session; the scenario's columns again.
  parts_.scenarios->applySelection(parts_.scenarios->selection());
  parts_.run->setViewPaused(false);
}

void RecordingsWorkflow::advancePlayback() {
  if (parts_.session.playing()) {
    parts_.session.advance(static_cast<double>(playClock_.restart()) * 1e-3);
  }
}

void RecordingsWorkflow::onPlayhead(double time) {
  timeline_->setPlayhead(time);
  if (!parts_.plots->following()) parts_.plots->setCursorTime(time);
  parts_.cursor->showAt(time);
}

void RecordingsWorkflow::onParametersChangedForWhatIf() {
  RecordingSession& session = parts_.session;
  ParameterSet& parameters = parts_.parameters;
  if (loadingRecording_ || !session.isOpen()) return;
  const std::vector<ParameterDifference> changes =
      parameters.differences(session.recording().parameters(), parameters.values());
  if (changes.empty()) {
    session.clearWhatIf();
    parts_.plots->clearGhost();
    whatIf_->showIdle(QStringLiteral("The recorded parameters: nothing to replay."));
    return;
  }
  QStringList parts;
  for (const ParameterDifference& d : changes) {
    parts << QStringLiteral("%1 %2 → %3")
                 .arg(QString::fromStdString(d.key))
                 .arg(d.before, 0, 'g', 6)
                 .arg(d.after, 0, 'g', 6);
  }
  session.requestWhatIf(parameters.values(), parts.join(QStringLiteral(", ")));
  whatIf_->showRunning(parts.join(QStringLiteral(", ")));
  whatIfDock_->raise();  // the list of what moved
}

void RecordingsWorkflow::onWhatIfFinished() {
  const WhatIfResult* result = parts_.session.whatIf();
  if (result == nullptr) {
    parts_.plots->clearGhost();
    return;
  }
  std::vector<TimePlots::GhostTransition> transitions;
  for (const app::RecordedEvent& t : result->replayedTransitions) {
    transitions.push_back(
        {t.time, t.robot,
         QStringLiteral("what-if t = %1 s  robot %2\n%3 %4 → %5\nguard: %6")
             .arg(QString::number(t.time, 'f', 3))
             .arg(t.robot)
             .arg(QString::fromStdString(t.machine), QString::fromStdString(t.from),
                  QString::fromStdString(t.to), QString::fromStdString(t.guard))});
  }
  parts_.plots->setGhost(result->states, std::move(transitions));
  whatIf_->showResult(*result);
}

// --- compare -----------------------------------------------------------------------------

void RecordingsWorkflow::takeLiveRunSnapshot() {
  if (parts_.store.empty()) return;
  lastLiveRun_ =
      snapshotOf(parts_.store, parts_.log, parts_.parameters.values(),
                 QStringLiteral("last live run, %1").arg(parts_.scenarios->selection().label));
  compare_->setLastRunAvailable(true, QString());
}

std::vector<LogEntry> RecordingsWorkflow::currentTransitions() const {
  std::vector<LogEntry> transitions;
  if (parts_.session.isOpen()) {
    // The whole recording, whatever the playhead.
    for (const app::RecordedEvent& e : parts_.session.recording().events()) {
      if (e.kind != app::RuntimeEvent::Kind::Transition) continue;
      if (const std::optional<LogEntry> entry = logEntryOf(e)) transitions.push_back(*entry);
    }
    return transitions;
  }
  for (const LogEntry& e : parts_.log.entries()) {
    if (e.kind == LogEntry::Kind::Transition) transitions.push_back(e);
  }
  return transitions;
}

core::ControlParameters RecordingsWorkflow::currentRunParameters() const {
  return parts_.session.isOpen() ? parts_.session.recording().parameters()
                                 : parts_.parameters.values();
}

bool RecordingsWorkflow::overlayRecording(const QString& csvPath) {
  try {
    const app::Recording recording = app::readRecording(csvPath);
    overlay_ =
        snapshotOf(recording, QStringLiteral("recording %1").arg(QFileInfo(csvPath).fileName()));
  } catch (const std::exception& error) {
    parts_.status->showBanner(QString::fromUtf8(error.what()), true);
    return false;
  }
  applyOverlay(QString());
  return true;
}

bool RecordingsWorkflow::overlayLastRun() {
  if (!lastLiveRun_) {
    parts_.status->showBanner(QStringLiteral("No live run has finished yet: run one, then compare"),
                              true);
    return false;
  }
  overlay_ = *lastLiveRun_;
  applyOverlay(QString());
  return true;
}

bool RecordingsWorkflow::alignOverlayAt(const QString& transitionKey) {
  if (!overlay_) return false;
  applyOverlay(transitionKey);
  return true;
}

void RecordingsWorkflow::clearOverlay() {
  overlay_.reset();
  parts_.plots->clearOverlay();
  compare_->setAlignments({}, QString());
  compare_->setDifferences({});
  compare_->setStatus(QStringLiteral("No overlay."));
}

void RecordingsWorkflow::forgetOverlay() {
  overlay_.reset();
  compare_->setStatus(QStringLiteral("No overlay."));
}

void RecordingsWorkflow::applyOverlay(const QString& preferredKey) {
  const std::vector<LogEntry> mine = currentTransitions();
  const QStringList keys = commonTransitionKeys(mine, overlay_->transitions);
  QString key = preferredKey;
  if (!keys.contains(key)) {
    key.clear();
    for (const QString& k : keys) {
      if (k.contains(QStringLiteral("Release"))) {
        key = k;
        break;
      }
    }
    if (key.isEmpty() && !keys.isEmpty()) key = keys.front();
  }
  overlayOffset_ = 0.0;
  if (!key.isEmpty()) {
    overlayOffset_ = *transitionTime(mine, key) - *transitionTime(overlay_->transitions, key);
  }
  parts_.plots->setOverlay(*overlay_, overlayOffset_);
  compare_->setAlignments(keys, key);
  compare_->setDifferences(
      parts_.parameters.differences(currentRunParameters(), overlay_->parameters));
  compare_->setStatus(
      key.isEmpty()
          ? QStringLiteral("Overlay: %1 (dashed), not aligned: the runs share no transition.")
                .arg(overlay_->label)
          : QStringLiteral("Overlay: %1 (dashed), aligned at its first %2: drawn %3 s shifted.")
                .arg(overlay_->label, key)
                .arg(overlayOffset_, 0, 'f', 3));
}

// --- drag and drop -----------------------------------------------------------------------

void RecordingsWorkflow::dragEnter(QDragEnterEvent* event) {
  const QMimeData* mime = event->mimeData();
  if (mime->hasUrls() && !mime->urls().isEmpty() &&
      isRecordingFile(mime->urls().front().toLocalFile())) {
    event->acceptProposedAction();
  }
}

void RecordingsWorkflow::drop(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (urls.isEmpty()) return;
  const QString path = urls.front().toLocalFile();
  if (!isRecordingFile(path)) return;
  event->acceptProposedAction();
  openRecording(path);
}

}  // namespace handover::ui
