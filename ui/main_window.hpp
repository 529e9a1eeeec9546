// The operator and tuning window: a shell that composes one workflow each (ui/window) for run
// control and the run's status, the choice of scenario or source, hardware profiles,
// recordings with what-if and compare, seed batches, and the remembered settings; it builds the
// views (ui/plots, ui/panels) and their docks and menus, and delegates its public API to the
// workflows. The data and the run live in ui/model.
#pragma once

#include <QJsonObject>
#include <QMainWindow>
#include <QString>
#include <memory>
#include <string>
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
#include "ui/window/window_parts.hpp"

class QAction;
class QDockWidget;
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
  const app::HardwareProfile* hardwareProfile() const;

  // --- recordings, compare and batches -------------------------------------------------
  // Opens a recording (CSV + sidecar): plots, band and log from it, its parameters in the
  // panel, the timeline shown. A file the reader refuses: its message, nothing else changes.
  bool openRecording(const QString& csvPath);
  void closeRecording();
  bool recordingOpen() const { return parts_->session.isOpen(); }
  // Overlays a second recording, or the last live run, aligned at a transition both have.
  bool overlayRecording(const QString& csvPath);
  bool overlayLastRun();
  bool alignOverlayAt(const QString& transitionKey);
  void clearOverlay();
  // N seeds of the selected scenario in the background (as --seeds N --jobs J).
  bool runBatch(int seeds, int jobs);
  // --- parts, for tests and the benchmarks ---------------------------------------------
  RunController& controller() { return parts_->controller; }
  SignalStore& store() { return store_; }
  EventLog& log() { return parts_->log; }
  ParameterSet& parameters() { return parts_->parameters; }
  TimePlots* timePlots() const { return parts_->plots; }
  LimitSurfacePlot* limitSurfacePlot() const { return parts_->limitSurface; }
  CameraView* cameraView() const { return parts_->camera; }
  ThresholdStrip* thresholdStrip() const { return parts_->thresholds; }
  ParameterPanel* parameterPanel() const { return parts_->parameterPanel; }
  LoopHealthPanel* loopHealthPanel() const { return parts_->loopHealth; }
  CursorReadout* cursorReadout() const { return parts_->cursor; }
  EventLogView* eventLogView() const { return parts_->eventView; }
  RecordingSession& recordingSession() { return parts_->session; }
  BatchController& batch() { return parts_->batch; }
  TimelineBar* timeline() const;
  WhatIfPanel* whatIfPanel() const;
  ComparePanel* comparePanel() const;
  BatchPanel* batchPanel() const;
  const RunSnapshot* overlay() const;
  double overlayOffset() const;
  const ScenarioSelection& selection() const;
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
  void buildDocks();
  void buildMenus();

  MainWindowOptions options_;
  app::ObjectDatabase objects_;
  std::unique_ptr<app::ScenarioCatalog> catalog_;
  SignalStore store_;
  // The models, views and workflows, as the workflows share them.
  std::unique_ptr<WindowParts> parts_;
  std::unique_ptr<RunStatus> status_;
  std::unique_ptr<RunControl> run_;
  std::unique_ptr<ScenarioChoice> scenarios_;
  std::unique_ptr<HardwareWorkflow> hardware_;
  std::unique_ptr<RecordingsWorkflow> recordings_;
  std::unique_ptr<BatchWorkflow> batches_;
  std::unique_ptr<WindowSettings> settings_;
};

}  // namespace handover::ui
