// ThresholdLayer: the threshold lines and their labels, their rows and colours, and their values
// from the parameters.
#include "ui/plots/threshold_layer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/plots/plot_style.hpp"

namespace handover::ui {
namespace {

constexpr double kNoThresholdValue = std::numeric_limits<double>::quiet_NaN();

}  // namespace

const char* thresholdSymbol(ThresholdKind kind) {
  switch (kind) {
    case ThresholdKind::ShareLevel:
      return "ν_s·f_z,i^w";
    case ThresholdKind::WithdrawLevel:
      return "ν_w·f_z,i^w";
    case ThresholdKind::Lift:
      return "ψ_z";
    case ThresholdKind::Pull:
      return "ψ_p";
    case ThresholdKind::PushBack:
      return "−ψ_p";
    case ThresholdKind::VirtualAngle:
      return "±ψ_ϑ";
    case ThresholdKind::SlipVelocity:
      return "±ψ_ω";
    case ThresholdKind::ServoTolerance:
      return "ε_v";
  }
  return "";
}

const char* thresholdParameterKey(ThresholdKind kind) {
  switch (kind) {
    case ThresholdKind::ShareLevel:
      return "fsm.share_ratio";
    case ThresholdKind::WithdrawLevel:
      return "fsm.withdraw_ratio";
    case ThresholdKind::Lift:
      return "fsm.lift_threshold";
    case ThresholdKind::Pull:
    case ThresholdKind::PushBack:
      return "fsm.pull_threshold";
    case ThresholdKind::VirtualAngle:
      return "fsm.virtual_angle_threshold";
    case ThresholdKind::SlipVelocity:
      return "fsm.slip_velocity_threshold";
    case ThresholdKind::ServoTolerance:
      return "servo.tolerance";
  }
  return "";
}

void ThresholdLayer::addColumn(int index) {
  columns_.emplace_back();
  // Thresholds of the machines this robot runs.
  const TimePlotColumn& column = grid_.column(index);
  if (column.runs(app::MachineKind::R2H)) {
    add(index, ThresholdKind::ShareLevel);
    add(index, ThresholdKind::WithdrawLevel);
    add(index, ThresholdKind::Lift);
    add(index, ThresholdKind::Pull);
  }
  if (column.runs(app::MachineKind::R2RGiver)) {
    add(index, ThresholdKind::Pull);
    add(index, ThresholdKind::VirtualAngle);
  }
  if (column.runs(app::MachineKind::R2RReceiver)) {
    add(index, ThresholdKind::PushBack);
    add(index, ThresholdKind::SlipVelocity);
  }
  if (column.runs(app::MachineKind::H2R) || column.runs(app::MachineKind::R2RReceiver)) {
    add(index, ThresholdKind::ServoTolerance);
  }
}

void ThresholdLayer::add(int index, ThresholdKind kind) {
  std::vector<Threshold>& thresholds = columns_[static_cast<std::size_t>(index)];
  QCustomPlot* plot = &grid_.plot();
  Threshold t;
  t.kind = kind;
  switch (kind) {
    case ThresholdKind::ShareLevel:
    case ThresholdKind::WithdrawLevel:
    case ThresholdKind::Lift:
      t.row = PlotRow::Forces;
      t.color = signalInfo(SignalId::VerticalForce).color;
      break;
    case ThresholdKind::Pull:
    case ThresholdKind::PushBack:
      t.row = PlotRow::Forces;
      t.color = signalInfo(SignalId::PullForce).color;
      break;
    case ThresholdKind::VirtualAngle:
      t.row = PlotRow::Slip;
      t.rightAxis = true;
      t.mirrored = true;
      t.color = signalInfo(SignalId::VirtualAngle).color;
      break;
    case ThresholdKind::SlipVelocity:
      t.row = PlotRow::Slip;
      t.mirrored = true;
      t.color = signalInfo(SignalId::SlipVelocity).color;
      break;
    case ThresholdKind::ServoTolerance:
      t.row = PlotRow::Servo;
      t.color = signalInfo(SignalId::ServoError).color;
      break;
  }
  QCPAxisRect* rect = grid_.column(index).rects[static_cast<std::size_t>(t.row)];
  QCPAxis* valueAxis = rect->axis(t.rightAxis ? QCPAxis::atRight : QCPAxis::atLeft);
  const Qt::PenStyle style =
      kind == ThresholdKind::ShareLevel || kind == ThresholdKind::WithdrawLevel ? Qt::DotLine
                                                                                : Qt::DashLine;
  for (int i = 0; i < (t.mirrored ? 2 : 1); ++i) {
    auto* line = new QCPItemStraightLine(plot);
    line->setClipAxisRect(rect);
    line->setPen(QPen(t.color, 1.2, style));
    for (QCPItemPosition* p : {line->point1, line->point2}) {
      p->setAxes(rect->axis(QCPAxis::atBottom), valueAxis);
    }
    line->setSelectable(false);
    t.lines[i] = line;
  }
  t.label = new QCPItemText(plot);
  t.label->setClipAxisRect(rect);
  t.label->position->setAxes(rect->axis(QCPAxis::atBottom), valueAxis);
  t.label->position->setAxisRect(rect);
  t.label->position->setTypeX(QCPItemPosition::ptAxisRectRatio);
  t.label->position->setTypeY(QCPItemPosition::ptPlotCoords);
  // ν_s·f_z,i^w sits below ν_w·f_z,i^w (both negative): its label goes under its line.
  t.label->setPositionAlignment(
      Qt::AlignRight | (kind == ThresholdKind::ShareLevel ? Qt::AlignTop : Qt::AlignBottom));
  t.label->setColor(t.color.darker(130));
  t.label->setFont(smallFont(7.5));
  t.label->setText(QString::fromUtf8(thresholdSymbol(kind)));
  t.value = kNoThresholdValue;
  // Labels of one row step leftwards, so that close thresholds do not print over each other.
  int sameRow = 0;
  for (const Threshold& other : thresholds) sameRow += other.row == t.row ? 1 : 0;
  t.labelX = 0.995 - 0.07 * sameRow;
  thresholds.push_back(t);
}

void ThresholdLayer::showEverywhere(ThresholdKind kind) {
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    const std::vector<Threshold>& thresholds = columns_[c];
    const bool has = std::any_of(thresholds.begin(), thresholds.end(),
                                 [kind](const Threshold& t) { return t.kind == kind; });
    if (!has) add(static_cast<int>(c), kind);
  }
  update();
}

void ThresholdLayer::setParameters(const core::ControlParameters& parameters) {
  parameters_ = parameters;
  update();
}

void ThresholdLayer::update() {
  const core::ControlParameters& p = parameters_;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    const app::RobotTelemetry& latest = store_.latest().robots[c];
    const double captured = latest.initialVerticalForce;  // f_z,i^w, NaN before
    for (Threshold& t : columns_[c]) {
      double value = kNoThresholdValue;
      switch (t.kind) {
        case ThresholdKind::ShareLevel:
          value = p.shareRatio * captured;
          break;
        case ThresholdKind::WithdrawLevel:
          value = p.withdrawRatio * captured;
          break;
        case ThresholdKind::Lift:
          value = p.liftThreshold;
          break;
        case ThresholdKind::Pull:
          value = p.pullThreshold;
          break;
        case ThresholdKind::PushBack:
          value = -p.pullThreshold;
          break;
        case ThresholdKind::VirtualAngle:
          value = p.virtualAngleThreshold;
          break;
        case ThresholdKind::SlipVelocity:
          value = p.slipVelocityThreshold;
          break;
        case ThresholdKind::ServoTolerance:
          value = p.servoTolerance * signalInfo(SignalId::ServoError).scale;
          break;
      }
      t.value = std::isfinite(value) ? value : kNoThresholdValue;
      const bool visible = std::isfinite(t.value);
      for (int i = 0; i < 2; ++i) {
        QCPItemStraightLine* line = t.lines[i];
        if (line == nullptr) continue;
        const double y = i == 0 ? t.value : -t.value;
        line->setVisible(visible);
        if (visible) {
          line->point1->setCoords(0.0, y);
          line->point2->setCoords(1.0, y);
        }
      }
      t.label->setVisible(visible);
      if (visible) t.label->position->setCoords(t.labelX, t.value);
    }
  }
}

double ThresholdLayer::value(ThresholdKind kind, int robot) const {
  if (robot < 0 || robot >= static_cast<int>(columns_.size())) return kNoThresholdValue;
  for (const Threshold& t : columns_[static_cast<std::size_t>(robot)]) {
    if (t.kind == kind) return t.value;
  }
  return kNoThresholdValue;
}

bool ThresholdLayer::visible(ThresholdKind kind, int robot) const {
  if (robot < 0 || robot >= static_cast<int>(columns_.size())) return false;
  for (const Threshold& t : columns_[static_cast<std::size_t>(robot)]) {
    if (t.kind == kind) return t.lines[0]->visible();
  }
  return false;
}

void ThresholdLayer::extendValueRange(int index, const QCPAxisRect* rect, bool rightAxis,
                                      QCPRange& values, bool& found) const {
  const TimePlotColumn& column = grid_.column(index);
  for (const Threshold& t : columns_[static_cast<std::size_t>(index)]) {
    if (!std::isfinite(t.value) || t.rightAxis != rightAxis ||
        column.rects[static_cast<std::size_t>(t.row)] != rect) {
      continue;
    }
    const double low = t.mirrored ? -std::abs(t.value) : t.value;
    const double high = t.mirrored ? std::abs(t.value) : t.value;
    values = found ? QCPRange(std::min(values.lower, low), std::max(values.upper, high))
                   : QCPRange(low, high);
    found = true;
  }
}

}  // namespace handover::ui
