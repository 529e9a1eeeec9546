// Loading and saving what the window remembers (window_settings.hpp).
#include "ui/window/window_settings.hpp"

#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>

#include "ui/main_window.hpp"
#include "ui/plots/time_plots.hpp"
#include "ui/window/run_control.hpp"
#include "ui/window/scenario_choice.hpp"
#include "ui/window/window_parts.hpp"

namespace handover::ui {

WindowSettings::WindowSettings(WindowParts& parts)
    : parts_(parts),
      settings_(
          parts.options.settingsFile.isEmpty()
              ? std::make_unique<QSettings>(QStringLiteral("Handover Studio"),
                                            QStringLiteral("Handover Studio"))
              : std::make_unique<QSettings>(parts.options.settingsFile, QSettings::IniFormat)) {}

WindowSettings::~WindowSettings() = default;

void WindowSettings::load() {
  QSettings& s = *settings_;
  MainWindow& window = parts_.window;
  RunControl& run = *parts_.run;
  ScenarioChoice& scenarios = *parts_.scenarios;
  window.restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
  window.restoreState(s.value(QStringLiteral("window/state")).toByteArray());
  run.restoreSpeed(s.value(QStringLiteral("run/speed"), 0).toInt());
  run.windowBox()->setValue(
      s.value(QStringLiteral("view/window"), parts_.plots->window()).toDouble());
  recordFolder_ = parts_.options.recordFolder;
  if (recordFolder_.isEmpty()) {
    recordFolder_ = s.value(QStringLiteral("run/recordFolder"),
                            QDir::home().filePath(QStringLiteral("HandoverStudio/recordings")))
                        .toString();
  }
  run.setRecording(s.value(QStringLiteral("run/record"), false).toBool());
  const QString file = s.value(QStringLiteral("scenario/file")).toString();
  const QString task = s.value(QStringLiteral("scenario/task")).toString();
  const QString object = s.value(QStringLiteral("scenario/object")).toString();
  bool chosen = false;
  if (!file.isEmpty()) {
    chosen = QFileInfo(file).isAbsolute() ? scenarios.openScenarioFile(file)
                                          : scenarios.selectShippedScenario(file);
  } else if (!task.isEmpty() && !object.isEmpty()) {
    chosen = scenarios.selectTaskAndObject(task.toStdString(), object.toStdString());
  }
  if (!chosen) scenarios.clearSelection();
}

void WindowSettings::save() {
  QSettings& s = *settings_;
  const ScenarioSelection& selection = parts_.scenarios->selection();
  s.setValue(QStringLiteral("window/geometry"), parts_.window.saveGeometry());
  s.setValue(QStringLiteral("window/state"), parts_.window.saveState());
  s.setValue(QStringLiteral("run/speed"), parts_.run->speedIndex());
  s.setValue(QStringLiteral("run/record"), parts_.run->recording());
  s.setValue(QStringLiteral("run/recordFolder"), recordFolder_);
  s.setValue(QStringLiteral("view/window"), parts_.plots->window());
  s.setValue(QStringLiteral("scenario/file"),
             selection.comboKey == QLatin1String("composed") ? QString() : selection.comboKey);
  s.setValue(QStringLiteral("scenario/task"), QString::fromStdString(selection.task));
  s.setValue(QStringLiteral("scenario/object"), QString::fromStdString(selection.object));
  s.sync();
}

void WindowSettings::chooseRecordFolder() {
  const QString folder = QFileDialog::getExistingDirectory(
      &parts_.window, QStringLiteral("Where Record writes"), recordFolder_);
  if (!folder.isEmpty()) recordFolder_ = folder;
}

}  // namespace handover::ui
