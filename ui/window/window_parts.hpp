// What the window's workflows share: the window with its options and resources, the data models,
// the views, and the workflows themselves, so that one workflow can ask another (a recording
// closes the hardware profile, a run's start shows the scenario's columns). MainWindow fills it
// as it builds them.
#pragma once

namespace handover::app {
class ObjectDatabase;
class ScenarioCatalog;
}  // namespace handover::app

namespace handover::ui {

class MainWindow;
struct MainWindowOptions;
class SignalStore;
class EventLog;
class ParameterSet;
class RunController;
class RecordingSession;
class BatchController;
class TimePlots;
class LimitSurfacePlot;
class CameraView;
class ThresholdStrip;
class ParameterPanel;
class LoopHealthPanel;
class CursorReadout;
class EventLogView;
class RunStatus;
class RunControl;
class ScenarioChoice;
class HardwareWorkflow;
class RecordingsWorkflow;
class BatchWorkflow;
class WindowSettings;

struct WindowParts {
  MainWindow& window;
  const MainWindowOptions& options;
  const app::ObjectDatabase& objects;
  const app::ScenarioCatalog& catalog;
  SignalStore& store;
  EventLog& log;
  ParameterSet& parameters;
  RunController& controller;
  RecordingSession& session;
  BatchController& batch;

  // The views (ui/plots, ui/panels), built by the window.
  TimePlots* plots = nullptr;
  LimitSurfacePlot* limitSurface = nullptr;
  CameraView* camera = nullptr;
  ThresholdStrip* thresholds = nullptr;
  ParameterPanel* parameterPanel = nullptr;
  LoopHealthPanel* loopHealth = nullptr;
  CursorReadout* cursor = nullptr;
  EventLogView* eventView = nullptr;

  // The workflows (ui/window), owned by the window.
  RunStatus* status = nullptr;
  RunControl* run = nullptr;
  ScenarioChoice* scenarios = nullptr;
  HardwareWorkflow* hardware = nullptr;
  RecordingsWorkflow* recordings = nullptr;
  BatchWorkflow* batches = nullptr;
  WindowSettings* settings = nullptr;
};

}  // namespace handover::ui
