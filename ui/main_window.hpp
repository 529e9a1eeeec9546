// The operator and tuning window: composes the run control (toolbar, menus, shortcuts), the
// live time plots, the threshold sliders, the limit-surface and camera views, the event log,
// the full parameter panel, the loop health and the cursor readout; keeps the layout and the
// last choices (QSettings). The data and the run live in ui/model; the views in ui/plots and
// ui/panels; this class only wires them.
#pragma once

#include <QElapsedTimer>
#include <QJsonObject>
#include <QMainWindow>
#include <QString>
#include <QTimer>
#include <memory>
#include <optional>
#include <vector>

#include "app/config/object_database.hpp"
#include "app/config/scenario_catalog.hpp"
#include "app/hardware/hardware_profile.hpp"
#include "ui/model/batch_controller.hpp"
#include "ui/model/event_log.hpp"
#include "ui/model/parameter_set.hpp"
#include "ui/model/recording_session.hpp"
#include "ui/model/run_controller.hpp"
#include "ui/model/run_snapshot.hpp"
#include "ui/model/signal_store.hpp"

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QDockWidget;
class QToolButton;
class QSettings;
class QToolBar;
class QDragEnterEvent;
class QDropEvent;

namespace handover::ui {

class TimePlots;
class LimitSurfacePlot;
class CameraView;
class EventLogView;
class ParameterPanel;
class ThresholdStrip;
class LoopHealthPanel;
class CursorReadout;
class TimelineBar;
class WhatIfPanel;
class ComparePanel;
class BatchPanel;

struct MainWindowOptions {
  QString resources;              // parameters.json, objects.json, scenarios/
  QString targetDirectory;        // the objects' target images; empty: the build's
  QString settingsFile;           // empty: the user's QSettings ("Handover Studio")
  QString recordFolder;           // where Record writes; empty: the last one or ~/HandoverStudio
  bool realtimePriority = false;  // ask for SCHED_FIFO / mlockall in real-time runs
  double connectTimeout = 5.0;    // s a hardware rig's device may take to answer at Start
};

// The scenario the window runs next.
struct ScenarioSelection {
  QString label;     // "h2r_r2h_object_A" (shown in the title)
  QString origin;    // the file, or "task … × object …, composed from …"
  QString file;      // the scenario file when it is one (for the sidecar)
  QString comboKey;  // its entry in the scenario chooser: the shipped file's name, an opened
                     // file's absolute path, or "composed"
  std::string task;
  std::string object;
  QJsonObject json;
};

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // Throws app::ConfigError when a resource file cannot be loaded.
  explicit MainWindow(MainWindowOptions options, QWidget* parent = nullptr);
  ~MainWindow() override;

  // --- what the toolbar and menus do (public for tests) --------------------------------
  bool startRun();
  void stopRun();
  void toggleHold();
  void emergencyStop();
  void setSpeed(app::RunSpeed speed);
  void setRecording(bool on);
  // Choose a shipped scenario by file name, a task × object, or any scenario file.
  bool selectShippedScenario(const QString& fileName);
  bool selectTaskAndObject(const std::string& task, const std::string& object);
  bool openScenarioFile(const QString& path);
  void setViewPaused(bool paused);
  bool exportPlots(const QString& path);

  // The Hardware profile source: a profile (resources/hardware/*.json) whose rig the next Start
  // connects and runs in real time; a profile the loader refuses shows its message and nothing
  // changes. Choosing a scenario, a task × object or a recording closes it.
  bool openHardwareProfile(const QString& path);
  void closeHardwareProfile();
  const app::HardwareProfile* hardwareProfile() const { return hardware_ ? &*hardware_ : nullptr; }

  // --- recordings, compare and batches (main_window_studies.cpp) -----------------------
  // Opens a recording (CSV + sidecar): plots, band and log from it, its parameters in the
  // panel, the timeline shown. A file the reader refuses: its message, nothing else changes.
  bool openRecording(const QString& csvPath);
  void closeRecording();
  bool recordingOpen() const { return session_->isOpen(); }
  // Overlays a second recording, or the last live run, aligned at a transition both have.
  bool overlayRecording(const QString& csvPath);
  bool overlayLastRun();
  bool alignOverlayAt(const QString& transitionKey);
  void clearOverlay();
  // N seeds of the selected scenario in the background (as --seeds N --jobs J).
  bool runBatch(int seeds, int jobs);
  // --- parts, for tests and the benchmarks ---------------------------------------------
  RunController& controller() { return *controller_; }
  SignalStore& store() { return store_; }
  EventLog& log() { return *log_; }
  ParameterSet& parameters() { return *parameters_; }
  TimePlots* timePlots() const { return plots_; }
  LimitSurfacePlot* limitSurfacePlot() const { return limitSurface_; }
  CameraView* cameraView() const { return camera_; }
  ThresholdStrip* thresholdStrip() const { return thresholds_; }
  ParameterPanel* parameterPanel() const { return parameterPanel_; }
  LoopHealthPanel* loopHealthPanel() const { return loopHealth_; }
  CursorReadout* cursorReadout() const { return cursor_; }
  EventLogView* eventLogView() const { return eventView_; }
  RecordingSession& recordingSession() { return *session_; }
  BatchController& batch() { return *batch_; }
  TimelineBar* timeline() const { return timeline_; }
  WhatIfPanel* whatIfPanel() const { return whatIf_; }
  ComparePanel* comparePanel() const { return compare_; }
  BatchPanel* batchPanel() const { return batchPanel_; }
  const RunSnapshot* overlay() const { return overlay_ ? &*overlay_ : nullptr; }
  double overlayOffset() const { return overlayOffset_; }
  const ScenarioSelection& selection() const { return selection_; }
  QString bannerText() const;
  QString statusText() const;
  QAction* action(const QString& objectName) const;
  // One frame of the 60 Hz view timer (drain, redraw what changed, status).
  void frame();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildActions();
  void buildToolBar();
  void buildDocks();
  void buildMenus();
  void loadSettings();
  void saveSettings();
  void applySelection(ScenarioSelection selection);
  void showSelectionInChoosers();
  // Fresh columns, store, log, limit-surface plot and cursor for a run of `robots` robots.
  void resetRunViews(int robots, const std::vector<std::vector<app::MachineKind>>& machines,
                     const QStringList& titles);
  void showHardwareProfile();
  bool startHardwareRun();
  int currentSourceIndex() const;
  void updateRunControls();
  void updateStatus();
  void updateLoopHealth();
  void showBanner(const QString& text, bool error);
  void showShortcuts();
  void showAbout();
  QString recordPathFor(const QString& label) const;
  // The recording folder exists (else a banner says so: false) and `path` is the run's file in it.
  bool prepareRecording(const QString& label, QString& path);
  QDockWidget* addDock(QWidget* widget, const QString& title, const QString& name,
                       Qt::DockWidgetArea area, bool closable = true);
  // main_window_studies.cpp
  void buildStudies(QDockWidget* tabbedWith);
  void onParametersChangedForWhatIf();
  void onWhatIfFinished();
  void onPlayhead(double time);
  void onBatchFinished();
  void takeLiveRunSnapshot();
  void applyOverlay(const QString& preferredKey);
  std::vector<LogEntry> currentTransitions() const;
  core::ControlParameters currentRunParameters() const;
  MainWindowOptions options_;
  app::ObjectDatabase objects_;
  std::unique_ptr<app::ScenarioCatalog> catalog_;
  std::unique_ptr<QSettings> settings_;
  SignalStore store_;
  EventLog* log_ = nullptr;
  ParameterSet* parameters_ = nullptr;
  RunController* controller_ = nullptr;
  ScenarioSelection selection_;
  std::optional<app::HardwareProfile> hardware_;  // the Hardware profile source when chosen
  bool connectingBanner_ = false;                 // "Connecting …" shown until the rig answers
  app::RunSpeed speed_ = app::RunSpeed::RealTime;
  bool recording_ = false;
  QString recordFolder_;
  QTimer frameTimer_;
  int frameCount_ = 0;
  std::uint64_t seenCameraSequence_ = 0;

  TimePlots* plots_ = nullptr;
  LimitSurfacePlot* limitSurface_ = nullptr;
  CameraView* camera_ = nullptr;
  ThresholdStrip* thresholds_ = nullptr;
  ParameterPanel* parameterPanel_ = nullptr;
  LoopHealthPanel* loopHealth_ = nullptr;
  CursorReadout* cursor_ = nullptr;
  EventLogView* eventView_ = nullptr;
  QLabel* banner_ = nullptr;
  RecordingSession* session_ = nullptr;
  BatchController* batch_ = nullptr;
  TimelineBar* timeline_ = nullptr;
  QToolBar* timelineBar_ = nullptr;
  WhatIfPanel* whatIf_ = nullptr;
  ComparePanel* compare_ = nullptr;
  BatchPanel* batchPanel_ = nullptr;
  QDockWidget* whatIfDock_ = nullptr;
  bool loadingRecording_ = false;
  QElapsedTimer playClock_;
  std::optional<RunSnapshot> lastLiveRun_;
  std::optional<RunSnapshot> overlay_;
  double overlayOffset_ = 0.0;
  QAction* openRecordingAction_ = nullptr;

  QComboBox* source_ = nullptr;
  QComboBox* scenario_ = nullptr;
  QComboBox* task_ = nullptr;
  QComboBox* object_ = nullptr;
  std::vector<QAction*> scenarioGroup_;  // the scenario, task and object choosers with labels
  QLabel* profileLabel_ = nullptr;       // the hardware profile in their place
  QAction* profileAction_ = nullptr;
  QComboBox* speedBox_ = nullptr;
  QDoubleSpinBox* windowBox_ = nullptr;
  QToolButton* estopButton_ = nullptr;
  QAction* startAction_ = nullptr;
  QAction* stopAction_ = nullptr;
  QAction* holdAction_ = nullptr;
  QAction* estopAction_ = nullptr;
  QAction* recordAction_ = nullptr;
  QAction* pauseAction_ = nullptr;
  QAction* exportAction_ = nullptr;
  QAction* openAction_ = nullptr;
  QAction* quitAction_ = nullptr;
  QLabel* statusTime_ = nullptr;
  QLabel* statusFactor_ = nullptr;
  QLabel* statusRobots_ = nullptr;
  QLabel* statusHold_ = nullptr;
  QLabel* statusVersion_ = nullptr;
  bool selecting_ = false;
};

}  // namespace handover::ui
