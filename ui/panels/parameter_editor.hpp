// One parameter's editor, generated from its schema entry: symbol, a spin box that accepts any
// number (so an out-of-range entry reaches the schema's check and is refused with its message
// rather than silently clamped), the unit, optionally a slider (logarithmic over ranges of two
// decades or more), and a reset-to-default button. A value is applied when the slider is
// released or the entry is confirmed; a refusal restores the set's value and is reported.
#pragma once

#include <QDoubleSpinBox>
#include <QWidget>
#include <string>

#include "ui/model/parameter_set.hpp"

class QLabel;
class QSlider;
class QToolButton;

namespace handover::ui {

class ParameterSpinBox : public QDoubleSpinBox {
  Q_OBJECT

 public:
  explicit ParameterSpinBox(QWidget* parent = nullptr);
  QString textFromValue(double value) const override;
  double valueFromText(const QString& text) const override;
  QValidator::State validate(QString& text, int& position) const override;
};

class ParameterEditor : public QWidget {
  Q_OBJECT

 public:
  ParameterEditor(ParameterSet& parameters, const app::ParameterSpec& spec, bool withSlider,
                  QWidget* parent = nullptr);

  const std::string& key() const { return spec_.key; }
  // Shows the set's value, the changed mark and the lock (no signal is sent).
  void sync();
  // Applies `value` as if entered by the user; returns false when refused.
  bool enter(double value);

  ParameterSpinBox* spinBox() const { return spin_; }
  QSlider* slider() const { return slider_; }
  QLabel* symbolLabel() const { return symbol_; }
  QToolButton* resetButton() const { return reset_; }

  // Slider position ↔ value (linear or logarithmic).
  int sliderPosition(double value) const;
  double sliderValue(int position) const;

 signals:
  void refused(const QString& message);
  void applied(const QString& key);

 private:
  void applyFromSpin();
  void applyFromSlider();
  void previewFromSlider(int position);
  QString toolTipText() const;

  ParameterSet& parameters_;
  app::ParameterSpec spec_;
  bool logarithmic_ = false;
  bool syncing_ = false;
  QLabel* symbol_ = nullptr;
  ParameterSpinBox* spin_ = nullptr;
  QLabel* unit_ = nullptr;
  QSlider* slider_ = nullptr;
  QToolButton* reset_ = nullptr;
};

}  // namespace handover::ui
