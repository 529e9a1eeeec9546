// The thresholds on the time plots: each guard's threshold as a line (± for the mirrored ones)
// with its symbol, in the row of the signal it bounds, at the value its parameter (and the
// captured f_z,i^w) gives.
#pragma once

#include <qcustomplot.h>

#include <QColor>
#include <cstdint>
#include <vector>

#include "core/params/control_parameters.hpp"
#include "ui/model/signal_store.hpp"
#include "ui/plots/time_plot_grid.hpp"

namespace handover::ui {

// The thresholds drawn on the plots, with the guard each belongs to.
enum class ThresholdKind : std::uint8_t {
  ShareLevel,      // ν_s·f_z,i^w (Eq. 14), forces row, once f_z,i^w is captured
  WithdrawLevel,   // ν_w·f_z,i^w (Eq. 15)
  Lift,            // ψ_z (Eq. 16) on f_z^w
  Pull,            // ψ_p (Eqs. 16, 17) on f_pull
  PushBack,        // −ψ_p (Eq. 19, R2R receiver)
  VirtualAngle,    // ±ψ_ϑ (Eq. 18, R2R giver) on ϑ_g
  SlipVelocity,    // ±ψ_ω (Eq. 20, R2R receiver) on ω
  ServoTolerance,  // ε_v (grasp guard) on ‖e‖
};
const char* thresholdSymbol(ThresholdKind kind);        // "ψ_p" …
const char* thresholdParameterKey(ThresholdKind kind);  // the schema key it is bound to

class ThresholdLayer {
 public:
  ThresholdLayer(TimePlotGrid& grid, const SignalStore& store) : grid_(grid), store_(store) {}

  // No columns (the grid was reset, its items deleted).
  void reset() { columns_.clear(); }
  // The thresholds of the machines the grid's next column runs, in its rows.
  void addColumn(int index);
  // Draws a threshold in every column that does not have it yet.
  void showEverywhere(ThresholdKind kind);

  void setParameters(const core::ControlParameters& parameters);
  // Places every threshold at its parameter's value; hides those without a value (f_z,i^w not
  // captured yet).
  void update();

  double value(ThresholdKind kind, int robot) const;  // display units; NaN: hidden or none
  bool visible(ThresholdKind kind, int robot) const;
  // Widens `values` (found: it holds something already) by the thresholds shown on one side of
  // a rect of the column, so that a value axis fitted to it shows them.
  void extendValueRange(int index, const QCPAxisRect* rect, bool rightAxis, QCPRange& values,
                        bool& found) const;

 private:
  struct Threshold {
    ThresholdKind kind;
    PlotRow row;
    bool rightAxis = false;
    bool mirrored = false;  // ± the value
    QColor color;
    QCPItemStraightLine* lines[2] = {nullptr, nullptr};
    QCPItemText* label = nullptr;
    double value = 0.0;     // display units; NaN: hidden
    double labelX = 0.995;  // the label's place along the row (axis-rect ratio)
  };

  void add(int index, ThresholdKind kind);

  TimePlotGrid& grid_;
  const SignalStore& store_;
  core::ControlParameters parameters_;
  std::vector<std::vector<Threshold>> columns_;  // per column
};

}  // namespace handover::ui
