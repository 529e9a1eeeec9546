// ParameterEditor: the spin box, the slider mapping, applying and refusing values.
#include "ui/panels/parameter_editor.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QSlider>
#include <QToolButton>
#include <cmath>

namespace handover::ui {
namespace {

constexpr int kSliderSteps = 1000;

QString unitText(const std::string& unit) {
  return unit == "1" ? QString() : QString::fromStdString(unit);
}

// Three significant digits: what a slider position means.
double roundSignificant(double value, int digits) {
  if (value == 0.0 || !std::isfinite(value)) return value;
  const double magnitude = std::pow(10.0, digits - 1 - std::floor(std::log10(std::abs(value))));
  return std::round(value * magnitude) / magnitude;
}

}  // namespace

ParameterSpinBox::ParameterSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
  setRange(-1e15, 1e15);
  setDecimals(12);
  setKeyboardTracking(false);
  setAccelerated(true);
  setCorrectionMode(QAbstractSpinBox::CorrectToPreviousValue);
  setButtonSymbols(QAbstractSpinBox::UpDownArrows);
  setMinimumWidth(86);
  setMaximumWidth(110);
  setAlignment(Qt::AlignRight);
}

QString ParameterSpinBox::textFromValue(double value) const {
  return QString::number(value, 'g', 6);
}

double ParameterSpinBox::valueFromText(const QString& text) const {
  return text.trimmed().toDouble();
}

QValidator::State ParameterSpinBox::validate(QString& text, int& /*position*/) const {
  const QString trimmed = text.trimmed();
  if (trimmed.isEmpty() || trimmed == QLatin1String("-") || trimmed == QLatin1String("+") ||
      trimmed.endsWith(QLatin1Char('e')) || trimmed.endsWith(QLatin1Char('E')) ||
      trimmed.endsWith(QLatin1String("e-")) || trimmed.endsWith(QLatin1String("E-"))) {
    return QValidator::Intermediate;
  }
  bool ok = false;
  trimmed.toDouble(&ok);
  return ok ? QValidator::Acceptable : QValidator::Invalid;
}

ParameterEditor::ParameterEditor(ParameterSet& parameters, const app::ParameterSpec& spec,
                                 bool withSlider, QWidget* parent)
    : QWidget(parent), parameters_(parameters), spec_(spec) {
  logarithmic_ = spec_.min > 0.0 && spec_.max / spec_.min >= 100.0;
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  symbol_ = new QLabel(QString::fromStdString(spec_.symbol), this);
  symbol_->setMinimumWidth(withSlider ? 34 : 70);
  layout->addWidget(symbol_);
  if (withSlider) {
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setRange(0, kSliderSteps);
    slider_->setPageStep(kSliderSteps / 20);
    slider_->setMinimumWidth(90);
    layout->addWidget(slider_, 1);
    connect(slider_, &QSlider::sliderMoved, this, &ParameterEditor::previewFromSlider);
    connect(slider_, &QSlider::sliderReleased, this, &ParameterEditor::applyFromSlider);
    connect(slider_, &QSlider::valueChanged, this, [this](int position) {
      // Keyboard and page steps (not a drag): applied at once.
      if (!syncing_ && !slider_->isSliderDown()) {
        previewFromSlider(position);
        applyFromSlider();
      }
    });
  }
  spin_ = new ParameterSpinBox(this);
  const double span = spec_.max - spec_.min;
  spin_->setSingleStep(logarithmic_ ? roundSignificant(spec_.defaultValue / 10.0, 1)
                                    : roundSignificant(span / 100.0, 1));
  layout->addWidget(spin_);
  unit_ = new QLabel(unitText(spec_.unit), this);
  unit_->setMinimumWidth(36);
  layout->addWidget(unit_);
  reset_ = new QToolButton(this);
  reset_->setText(QStringLiteral("↺"));
  reset_->setAutoRaise(true);
  reset_->setToolTip(QStringLiteral("reset %1 to its default %2 %3")
                         .arg(QString::fromStdString(spec_.symbol),
                              QString::number(spec_.defaultValue, 'g', 6), unitText(spec_.unit)));
  layout->addWidget(reset_);
  connect(reset_, &QToolButton::clicked, this, [this] { enter(spec_.defaultValue); });
  connect(spin_, &QDoubleSpinBox::editingFinished, this, &ParameterEditor::applyFromSpin);
  // Keyboard tracking is off: valueChanged comes with an arrow step or a confirmed entry.
  connect(spin_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double) { applyFromSpin(); });

  const QString tip = toolTipText();
  for (QWidget* w : std::initializer_list<QWidget*>{symbol_, spin_, unit_}) w->setToolTip(tip);
  if (slider_ != nullptr) slider_->setToolTip(tip);
  sync();
}

QString ParameterEditor::toolTipText() const {
  return QStringLiteral("<b>%1</b> — %2<br/>%3<br/>%4<br/>range [%5, %6] %7, default %8%9")
      .arg(QString::fromStdString(spec_.symbol).toHtmlEscaped(), QString::fromStdString(spec_.key),
           QString::fromStdString(spec_.equation),
           QString::fromStdString(spec_.description).toHtmlEscaped(),
           QString::number(spec_.min, 'g', 6), QString::number(spec_.max, 'g', 6),
           unitText(spec_.unit), QString::number(spec_.defaultValue, 'g', 6),
           spec_.live ? QStringLiteral("; changes while a task runs")
                      : QStringLiteral("; <i>not live</i>: taken when a task starts"));
}

int ParameterEditor::sliderPosition(double value) const {
  double fraction = 0.0;
  if (logarithmic_) {
    fraction = std::log(std::max(value, spec_.min) / spec_.min) / std::log(spec_.max / spec_.min);
  } else {
    fraction = (value - spec_.min) / (spec_.max - spec_.min);
  }
  return static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * kSliderSteps));
}

double ParameterEditor::sliderValue(int position) const {
  const double fraction = static_cast<double>(position) / kSliderSteps;
  const double value = logarithmic_ ? spec_.min * std::pow(spec_.max / spec_.min, fraction)
                                    : spec_.min + fraction * (spec_.max - spec_.min);
  return std::clamp(roundSignificant(value, 3), spec_.min, spec_.max);
}

void ParameterEditor::sync() {
  syncing_ = true;
  const double value = parameters_.value(spec_.key);
  spin_->setValue(value);
  if (slider_ != nullptr) slider_->setValue(sliderPosition(value));
  const bool changed = !parameters_.isDefault(spec_.key);
  QFont font = symbol_->font();
  font.setBold(changed);
  symbol_->setFont(font);
  symbol_->setText(QString::fromStdString(spec_.symbol) +
                   (changed ? QStringLiteral(" •") : QString()));
  reset_->setEnabled(changed && !parameters_.locked(spec_.key));
  const bool locked = parameters_.locked(spec_.key);
  spin_->setEnabled(!locked);
  if (slider_ != nullptr) slider_->setEnabled(!locked);
  const QString tip = locked ? toolTipText() + QStringLiteral("<br/><b>locked:</b> ") +
                                   parameters_.lockReason(spec_.key).toHtmlEscaped()
                             : toolTipText();
  spin_->setToolTip(tip);
  if (slider_ != nullptr) slider_->setToolTip(tip);
  syncing_ = false;
}

bool ParameterEditor::enter(double value) {
  if (const std::optional<QString> refusal = parameters_.set(spec_.key, value)) {
    sync();
    emit refused(*refusal);
    return false;
  }
  sync();
  emit applied(QString::fromStdString(spec_.key));
  return true;
}

void ParameterEditor::applyFromSpin() {
  if (syncing_) return;
  const double value = spin_->value();
  if (value == parameters_.value(spec_.key)) return;
  enter(value);
}

void ParameterEditor::previewFromSlider(int position) {
  syncing_ = true;
  spin_->setValue(sliderValue(position));
  syncing_ = false;
}

void ParameterEditor::applyFromSlider() {
  if (syncing_ || slider_ == nullptr) return;
  const double value = sliderValue(slider_->value());
  if (value == parameters_.value(spec_.key)) return;
  enter(value);
}

}  // namespace handover::ui
