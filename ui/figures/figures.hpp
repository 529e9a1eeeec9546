// Publication figures drawn with the window's own plots, offscreen, to PNG, PDF or SVG: from a
// recording the forces and torque with thresholds and the state band (paper Figures 7, 10, 14),
// the physical handover zoomed in (Figure 8), the slip velocity with its thresholds; from a study
// report a metric with its 95 % interval over the grid.
#pragma once

#include <qcustomplot.h>

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <iosfwd>
#include <memory>
#include <optional>
#include <stdexcept>

#include "ui/model/event_log.hpp"
#include "ui/model/recording_session.hpp"
#include "ui/model/signal_store.hpp"
#include "ui/plots/time_plots.hpp"

namespace handover::ui {

enum class FigureKind { Forces, Handover, Slip, Sweep };
// "forces", "handover", "slip", "sweep"; nullopt for another name.
std::optional<FigureKind> figureKindFromName(const QString& name);
const char* figureKindName(FigureKind kind);

class FigureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FigureOptions {
  int width = 1400;  // px (PNG at twice that); PDF and SVG in the same proportions
  int height = 800;
  std::optional<double> from;  // s: the time range (default: the kind's)
  std::optional<double> to;
};

// A recording's figure: the time plots of the window on its whole run (forces, slip) or on the
// physical handover (handover: 1.5 s either side of the first release cue: a transition to
// MoveBack in H2R or to Release in R2H and R2R), only the rows the kind shows.
class RecordingFigure {
 public:
  // Throws FigureError: unreadable recording (the reader's message), a kind that is not one of
  // a recording's, no handover to zoom on, an empty or inverted time range.
  RecordingFigure(FigureKind kind, const QString& csvPath, const FigureOptions& options);

  TimePlots& plots() { return *plots_; }
  const app::Recording& recording() const { return session_->recording(); }
  // The time range drawn.
  double from() const { return from_; }
  double to() const { return to_; }
  // .png, .pdf or .svg by suffix; false with the message on failure.
  bool exportTo(const QString& path, QString* error);

 private:
  SignalStore store_;
  EventLog log_;
  std::unique_ptr<RecordingSession> session_;
  std::unique_ptr<TimePlots> plots_;
  double from_ = 0.0;
  double to_ = 0.0;
};

// A study report's metric over its grid: one series per scenario, the mean and its 95 %
// interval (success_rate: the rate and its Wilson interval) at each point. X is the value of the
// grid's only key; with more keys (or none) the point's number, labelled with its values.
class SweepFigure {
 public:
  // Throws FigureError: not a study report, a metric no point has (the message lists them).
  SweepFigure(const QJsonObject& report, const QString& metric, const FigureOptions& options);

  QCustomPlot& plot() { return *plot_; }
  int series() const { return series_; }
  bool exportTo(const QString& path, QString* error);

 private:
  std::unique_ptr<QCustomPlot> plot_;
  int series_ = 0;
};

// The figure command: `--figure KIND --recording FILE --out F [--from S] [--to S] [--size WxH]`,
// `--figure sweep --study-report R --metric K --out F [--size WxH]`. 0 written, 2 for a usage
// error or a figure that cannot be drawn (the message says why). Needs a QApplication.
int runFigureCommand(const QStringList& arguments, std::ostream& out, std::ostream& err);
void printFigureUsage(std::ostream& out);

}  // namespace handover::ui
