// What the window remembers between sessions (QSettings): its geometry and dock layout, the run
// speed, Record and the folder it writes to, the plots' window, and the scenario choosers' last
// choice (a shipped or opened scenario file, or a task × object).
#pragma once

#include <QString>
#include <memory>

class QSettings;

namespace handover::ui {

struct WindowParts;

class WindowSettings {
 public:
  // The settings file of the options, or the user's ("Handover Studio") when it is empty.
  explicit WindowSettings(WindowParts& parts);
  ~WindowSettings();

  void load();
  void save();

  // Where Record writes: the options' folder, else the last one chosen, else
  // ~/HandoverStudio/recordings.
  const QString& recordFolder() const { return recordFolder_; }
  // File ▸ Recording folder…: asks for another folder.
  void chooseRecordFolder();

 private:
  WindowParts& parts_;
  std::unique_ptr<QSettings> settings_;
  QString recordFolder_;
};

}  // namespace handover::ui
