// The choice of what runs next: the Source chooser (simulated world, recording, hardware
// profile) and, for the simulated world, a shipped scenario, a task × object composed from the
// task's template, or any scenario file; the choice shown in the choosers, the window's title
// and the plots' columns.
#pragma once

#include <QObject>
#include <QString>
#include <string>
#include <vector>

#include "ui/main_window.hpp"

class QAction;
class QComboBox;
class QToolBar;

namespace handover::ui {

struct WindowParts;

class ScenarioChoice : public QObject {
  Q_OBJECT

 public:
  explicit ScenarioChoice(WindowParts& parts);

  // The Source chooser, then the scenario, task and object choosers.
  void buildChoosers(QToolBar& bar);

  bool selectShippedScenario(const QString& fileName);
  bool selectTaskAndObject(const std::string& task, const std::string& object);
  bool openScenarioFile(const QString& path);
  // Makes `selection` the next run's (closing a recording or a hardware profile) and, while no
  // run goes, shows its columns.
  void applySelection(ScenarioSelection selection);
  const ScenarioSelection& selection() const { return selection_; }
  // Nothing chosen (the settings named a scenario that no longer loads).
  void clearSelection() { selection_ = {}; }

  // The Source chooser on the source in use (0 simulated, 1 recording, 2 hardware profile).
  int currentSourceIndex() const;
  void showCurrentSource();
  void showSource(int index);
  // The choosers while a run goes or connects: the source fixed, the scenario choosers off, and
  // hidden while a hardware profile is the source.
  void showRunState(bool running, bool connecting);

 private:
  void buildSourceChooser(QToolBar& bar);
  void buildScenarioChoosers(QToolBar& bar);
  void showSelectionInChoosers();

  WindowParts& parts_;
  ScenarioSelection selection_;
  QComboBox* source_ = nullptr;
  QComboBox* scenario_ = nullptr;
  QComboBox* task_ = nullptr;
  QComboBox* object_ = nullptr;
  std::vector<QAction*> scenarioGroup_;  // the scenario, task and object choosers with labels
  bool selecting_ = false;
};

}  // namespace handover::ui
