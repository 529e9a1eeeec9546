// The Hardware profile source: a profile (resources/hardware/*.json) whose rig the next Start
// connects and runs in real time; its name and task in the toolbar in place of the scenario
// choosers, its robots' columns and devices shown, the "Connecting …" banner until the rig
// answers.
#pragma once

#include <QString>
#include <optional>

#include "app/hardware/hardware_profile.hpp"

class QAction;
class QLabel;
class QToolBar;

namespace handover::ui {

struct WindowParts;

class HardwareWorkflow {
 public:
  explicit HardwareWorkflow(WindowParts& parts) : parts_(parts) {}

  // The profile's label, hidden until a profile is chosen.
  void buildProfileLabel(QToolBar& bar);

  // A profile the loader refuses shows its message and nothing changes.
  bool openHardwareProfile(const QString& path);
  // Back to the simulated scenario chosen before (not while a run goes or connects).
  void closeHardwareProfile();
  bool chosen() const { return hardware_.has_value(); }
  const app::HardwareProfile* profile() const { return hardware_ ? &*hardware_ : nullptr; }
  // Another source is chosen: the profile is dropped (nothing else changes).
  void forget() { hardware_.reset(); }

  bool startHardwareRun();
  // The profile's label while it is the source; the "Connecting …" banner goes once connected.
  void showRunState(bool running, bool connecting);

 private:
  void showHardwareProfile();

  WindowParts& parts_;
  std::optional<app::HardwareProfile> hardware_;  // the Hardware profile source when chosen
  bool connectingBanner_ = false;                 // "Connecting …" shown until the rig answers
  QLabel* profileLabel_ = nullptr;                // the hardware profile in the choosers' place
  QAction* profileAction_ = nullptr;
};

}  // namespace handover::ui
