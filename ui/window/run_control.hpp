// Run control: the run's actions (Start, Stop, Hold, E-stop, Record, Pause view, Export, Open
// scenario, Quit) with their shortcuts, their part of the Run toolbar (the E-STOP button, the
// speed and the plots' window), the enabled state of every run control, and the 60 Hz frame
// that drains the run into the views.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <cstdint>
#include <vector>

#include "app/runtime/machine_kind.hpp"
#include "app/session/live_run.hpp"

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QToolBar;
class QToolButton;

namespace handover::ui {

struct WindowParts;

// The actions run control makes; the menus and the shortcut list show them too.
struct RunActions {
  QAction* start = nullptr;
  QAction* stop = nullptr;
  QAction* hold = nullptr;
  QAction* estop = nullptr;
  QAction* record = nullptr;
  QAction* pauseView = nullptr;
  QAction* exportPlots = nullptr;
  QAction* openScenario = nullptr;
  QAction* quit = nullptr;
};

class RunControl : public QObject {
  Q_OBJECT

 public:
  explicit RunControl(WindowParts& parts);

  void buildActions();
  // Start … Pause view, after the source and scenario choosers.
  void buildToolBar(QToolBar& bar);
  // The run's and the views' signals: state and messages, parameters, the plots' cursor, the
  // event log's entries.
  void connectRunAndViews();
  void startFrames();
  void stopFrames();
  const RunActions& actions() const { return actions_; }
  QDoubleSpinBox* windowBox() const { return windowBox_; }

  bool startRun();
  void stopRun();
  void toggleHold();
  void emergencyStop();
  void setSpeed(app::RunSpeed speed);
  void setRecording(bool on);
  bool recording() const { return recording_; }
  void setViewPaused(bool paused);
  bool exportPlots(const QString& path);
  void updateRunControls();
  // One frame of the 60 Hz view timer (drain, redraw what changed, status).
  void frame();

  // The speed chosen for the next run as its place in the speed chooser (the settings keep it).
  int speedIndex() const;
  // Adopts the speed at `index` of the chooser (out of range: keeps the one chosen).
  void restoreSpeed(int index);
  // Fresh columns, store, log, limit-surface plot and cursor for a run of `robots` robots.
  void resetRunViews(int robots, const std::vector<std::vector<app::MachineKind>>& machines,
                     const QStringList& titles);
  // The recording folder exists (else a banner says so: false) and `path` is the run's file in it.
  bool prepareRecording(const QString& label, QString& path);

 private:
  QString recordPathFor(const QString& label) const;

  WindowParts& parts_;
  RunActions actions_;
  QComboBox* speedBox_ = nullptr;
  QDoubleSpinBox* windowBox_ = nullptr;
  QToolButton* estopButton_ = nullptr;
  app::RunSpeed speed_ = app::RunSpeed::RealTime;
  bool recording_ = false;
  QTimer frameTimer_;
  int frameCount_ = 0;
  std::uint64_t seenCameraSequence_ = 0;
};

}  // namespace handover::ui
