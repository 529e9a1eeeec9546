// The parameter panels: the strip of the six guard thresholds that is always visible (ψ_z, ψ_p,
// ψ_ϑ, ψ_ω, ν_s, ν_w with sliders), and the full panel generated from the schema — every
// parameter in its group, the equation in the tooltip, reset to default, changed values marked,
// the parameters that are not live locked while a task runs — with the parameter version the
// worker echoes and saving, loading and comparing parameter sets.
#pragma once

#include <QWidget>
#include <string>
#include <vector>

#include "ui/model/parameter_set.hpp"
#include "ui/panels/parameter_editor.hpp"

class QLabel;
class QPushButton;

namespace handover::ui {

class ThresholdStrip : public QWidget {
  Q_OBJECT

 public:
  static const std::vector<std::string>& keys();  // the six thresholds, in display order
  explicit ThresholdStrip(ParameterSet& parameters, QWidget* parent = nullptr);
  ParameterEditor* editor(const std::string& key) const;
  QString message() const;

 private:
  std::vector<ParameterEditor*> editors_;
  QLabel* message_ = nullptr;
};

class ParameterPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ParameterPanel(ParameterSet& parameters, QWidget* parent = nullptr);

  ParameterEditor* editor(const std::string& key) const;
  QString message() const;
  void setMessage(const QString& text, bool error);
  // The versions: the last one sent and the one the worker runs with (echoed).
  void setVersions(std::uint32_t sent, std::uint32_t adopted, bool running);
  QString versionText() const;

  // File actions (the dialogs ask for a path; the *To/*From variants take one, for tests).
  void saveTo(const QString& path);
  void loadFrom(const QString& path);
  void compareWith(const QString& path);

 private:
  void save();
  void load();
  void compare();

  ParameterSet& parameters_;
  std::vector<ParameterEditor*> editors_;
  QLabel* message_ = nullptr;
  QLabel* version_ = nullptr;
};

}  // namespace handover::ui
