// The paper's Figure 3, live: for each finger of each robot the normalised limit surface
// (f̃_t, τ̃_n) of docs/method.md §1 — the boundary (|f̃_LS(c̃)|, ±τ̃_LS(c̃)) over every centre of
// rotation —, the LS point at the finger's current c̃, the load point with its last 2 s as a trail,
// coloured inside (green) or outside (red) the LS, and the finger's f_nLS beside its measured f_n.
#pragma once

#include <qcustomplot.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/contact/limit_surface.hpp"
#include "ui/model/signal_store.hpp"

namespace handover::ui {

class LimitSurfacePlot : public QCustomPlot {
  Q_OBJECT

 public:
  static constexpr double kTrailSeconds = 2.0;

  explicit LimitSurfacePlot(const SignalStore& store, QWidget* parent = nullptr);

  // Rows for `robots` robots; the boundary drawn for the pressure exponent k of `curves`.
  void configure(int robots, std::shared_ptr<const core::LimitSurfaceCurves> curves);
  void refresh();  // re-draws when the store has new data
  // For tests: the points of the trail of a finger (inside + outside) and the caption.
  int trailPoints(int robot, int finger) const;
  QString caption(int robot, int finger) const;

 private:
  struct Finger {
    QCPAxisRect* rect = nullptr;
    QCPCurve* boundary = nullptr;
    QCPCurve* inside = nullptr;   // trail samples inside the LS
    QCPCurve* outside = nullptr;  // trail samples outside
    QCPCurve* trail = nullptr;    // the trail as a line
    QCPCurve* head = nullptr;     // the newest load point
    QCPCurve* lsPoint = nullptr;  // the LS point at the current CoR
    QCPTextElement* title = nullptr;
  };

  void buildFinger(Finger& finger, int row, int column, const QString& name);

  const SignalStore& store_;
  std::shared_ptr<const core::LimitSurfaceCurves> curves_;
  std::vector<std::array<Finger, 2>> robots_;
  std::uint64_t seenRevision_ = ~0ull;
};

}  // namespace handover::ui
