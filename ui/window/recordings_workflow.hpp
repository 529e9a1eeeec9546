// Recordings and what-if: opening a recorded run (menu, source chooser, drag and drop) with its
// timeline and playhead, re-running it in the background with changed parameters (the what-if
// panel and the hatched ghost under the recorded states), and the compare overlay of a second
// recording or the last live run aligned at a transition both have.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <optional>
#include <vector>

#include "core/params/control_parameters.hpp"
#include "ui/model/event_log.hpp"
#include "ui/model/run_snapshot.hpp"

class QAction;
class QDockWidget;
class QDragEnterEvent;
class QDropEvent;
class QToolBar;

namespace handover::ui {

struct WindowParts;
class TimelineBar;
class WhatIfPanel;
class ComparePanel;

class RecordingsWorkflow : public QObject {
  Q_OBJECT

 public:
  explicit RecordingsWorkflow(WindowParts& parts);

  // The Open recording action, the timeline (a bottom toolbar, hidden until a recording is
  // open), the what-if and compare docks (the window tabs them with the others).
  void buildStudies();
  QDockWidget* whatIfDock() const { return whatIfDock_; }
  QDockWidget* compareDock() const { return compareDock_; }
  QAction* openAction() const { return openRecordingAction_; }
  TimelineBar* timeline() const { return timeline_; }
  WhatIfPanel* whatIfPanel() const { return whatIf_; }
  ComparePanel* comparePanel() const { return compare_; }

  // Plots, band and log from the recording, its parameters in the panel, the timeline shown. A
  // file the reader refuses: its message, nothing else changes.
  bool openRecording(const QString& csvPath);
  void closeRecording();
  // The playhead moves on by the wall time since the last frame while the timeline plays.
  void advancePlayback();

  bool overlayRecording(const QString& csvPath);
  bool overlayLastRun();
  bool alignOverlayAt(const QString& transitionKey);
  void clearOverlay();
  // A new run's views: no overlay.
  void forgetOverlay();
  const RunSnapshot* overlay() const { return overlay_ ? &*overlay_ : nullptr; }
  double overlayOffset() const { return overlayOffset_; }

  // Drag and drop onto the window: a recording file (.csv) is accepted and opened.
  void dragEnter(QDragEnterEvent* event);
  void drop(QDropEvent* event);

 private:
  void buildOpenAction();
  void buildTimeline();
  void onParametersChangedForWhatIf();
  void onWhatIfFinished();
  void onPlayhead(double time);
  void takeLiveRunSnapshot();
  void applyOverlay(const QString& preferredKey);
  std::vector<LogEntry> currentTransitions() const;
  core::ControlParameters currentRunParameters() const;

  WindowParts& parts_;
  QAction* openRecordingAction_ = nullptr;
  TimelineBar* timeline_ = nullptr;
  QToolBar* timelineBar_ = nullptr;
  WhatIfPanel* whatIf_ = nullptr;
  ComparePanel* compare_ = nullptr;
  QDockWidget* whatIfDock_ = nullptr;
  QDockWidget* compareDock_ = nullptr;
  bool loadingRecording_ = false;
  QElapsedTimer playClock_;
  std::optional<RunSnapshot> lastLiveRun_;
  std::optional<RunSnapshot> overlay_;
  double overlayOffset_ = 0.0;
};

}  // namespace handover::ui
