// Figures: a recording's time plots (the window's TimePlots on the recorded run, the kind's rows,
// the kind's time range), a study's sweep (QCustomPlot graphs with error bars), and the command.
#include "ui/figures/figures.hpp"

#include <QJsonArray>
#include <QJsonDocument>
#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <set>

#include "app/cli/command_line.hpp"
#include "app/config/json_fields.hpp"
#include "ui/plots/plot_export.hpp"

namespace handover::ui {
namespace {

constexpr double kHandoverMargin = 1.5;  // s either side of the release cue (Figure 8's zoom)

const char* const kKindNames[] = {"forces", "handover", "slip", "sweep"};

QString valuesLabel(const QJsonObject& values) {
  QStringList parts;
  for (auto it = values.begin(); it != values.end(); ++it) {
    parts << it.key() + QLatin1Char('=') + app::formatNumber(it.value().toDouble());
  }
  return parts.isEmpty() ? QStringLiteral("(defaults)") : parts.join(QStringLiteral("\n"));
}

}  // namespace

std::optional<FigureKind> figureKindFromName(const QString& name) {
  for (int k = 0; k < 4; ++k) {
    if (name == QLatin1String(kKindNames[k])) return static_cast<FigureKind>(k);
  }
  return std::nullopt;
}

const char* figureKindName(FigureKind kind) {
  return kKindNames[static_cast<int>(kind)];
}

RecordingFigure::RecordingFigure(FigureKind kind, const QString& csvPath,
                                 const FigureOptions& options) {
  if (kind == FigureKind::Sweep) {
    throw FigureError("--figure sweep draws a study report (--study-report), not a recording");
  }
  session_ = std::make_unique<RecordingSession>(store_, log_);
  if (const std::optional<QString> error = session_->open(csvPath)) {
    throw FigureError(error->toStdString());
  }
  const app::Recording& recording = session_->recording();
  const RecordedColumns columns = recordedColumns(recording.metadata());
  plots_ = std::make_unique<TimePlots>(store_, log_);
  plots_->configure(columns.machines, columns.titles);
  plots_->setParameters(recording.parameters());
  switch (kind) {
    case FigureKind::Forces:
    case FigureKind::Handover:
      plots_->setVisibleRows({PlotRow::Forces, PlotRow::Torque});
      break;
    case FigureKind::Slip:
      plots_->setVisibleRows({PlotRow::Slip});
      plots_->showThresholdEverywhere(ThresholdKind::SlipVelocity);
      break;
    case FigureKind::Sweep:
      break;
  }
  from_ = session_->startTime();
  to_ = session_->endTime();
  if (kind == FigureKind::Handover && !(options.from && options.to)) {
    const std::vector<app::RecordedEvent> transitions = recording.transitions();
    const auto cue = std::find_if(transitions.begin(), transitions.end(), [](const auto& t) {
      return t.to == "Release" || t.to == "MoveBack";
    });
    if (cue == transitions.end()) {
      throw FigureError((csvPath + QStringLiteral(": no handover to zoom on (no transition to "
                                                  "Release or MoveBack); draw --figure forces"))
                            .toStdString());
    }
    from_ = std::max(from_, cue->time - kHandoverMargin);
    to_ = std::min(to_, cue->time + kHandoverMargin);
  }
  if (options.from) from_ = *options.from;
  if (options.to) to_ = *options.to;
  if (!(to_ > from_)) {
    throw FigureError(QStringLiteral("the time range [%1, %2] s is empty; the recording spans "
                                     "[%3, %4] s")
                          .arg(app::formatNumber(from_), app::formatNumber(to_),
                               app::formatNumber(session_->startTime()),
                               app::formatNumber(session_->endTime()))
                          .toStdString());
  }
  plots_->resize(options.width, options.height);
  // A widget never shown gets no resize event, so QCustomPlot's viewport would stay at its first
  // size: the state labels and the value ticks would be fitted to that, not to the figure.
  plots_->setViewport(plots_->rect());
  plots_->showRange(from_, to_);
  plots_->redrawNow();
}

bool RecordingFigure::exportTo(const QString& path, QString* error) {
  return plots_->exportTo(path, error);
}

SweepFigure::SweepFigure(const QJsonObject& report, const QString& metric,
                         const FigureOptions& options) {
  if (report.value(QStringLiteral("report")).toString() !=
      QLatin1String("handover-studio study report")) {
    throw FigureError(
        "--study-report: not a study report (handover-studio --study … --report "
        "FILE writes them)");
  }
  const QJsonObject study = report.value(QStringLiteral("study")).toObject();
  const QJsonArray points = report.value(QStringLiteral("points")).toArray();
  const QJsonArray axes = study.value(QStringLiteral("axes")).toArray();
  QString onlyKey;
  if (axes.size() == 1) {
    const QJsonArray keys = axes[0].toObject().value(QStringLiteral("keys")).toArray();
    if (keys.size() == 1) onlyKey = keys[0].toString();
  }
  const bool rate = metric == QLatin1String("success_rate");
  std::set<QString> known{QStringLiteral("success_rate")};
  // Per scenario: x, y, the interval below and above.
  struct Series {
    QVector<double> x, y, below, above;
  };
  std::map<QString, Series> byScenario;
  std::vector<QString> order;
  QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
  std::map<QString, int> pointsSeen;  // per scenario: its points so far (their x without a key)
  for (const QJsonValue& value : points) {
    const QJsonObject point = value.toObject();
    const QString scenario = point.value(QStringLiteral("scenario")).toString();
    const QJsonObject metrics = point.value(QStringLiteral("metrics")).toObject();
    for (const QString& key : metrics.keys()) known.insert(key);
    if (byScenario.find(scenario) == byScenario.end()) order.push_back(scenario);
    Series& series = byScenario[scenario];
    double x = 0.0;
    if (!onlyKey.isEmpty()) {
      x = point.value(QStringLiteral("values")).toObject().value(onlyKey).toDouble();
    } else {
      x = static_cast<double>(pointsSeen[scenario]++);
      ticker->addTick(x, valuesLabel(point.value(QStringLiteral("values")).toObject()));
    }
    double mean = std::nan("");
    double low = std::nan("");
    double high = std::nan("");
    if (rate) {
      const QJsonArray interval = point.value(QStringLiteral("success_rate_ci95")).toArray();
      if (point.value(QStringLiteral("success_rate")).isDouble()) {
        mean = point.value(QStringLiteral("success_rate")).toDouble();
        low = interval[0].toDouble();
        high = interval[1].toDouble();
      }
    } else {
      const QJsonObject m = metrics.value(metric).toObject();
      if (m.value(QStringLiteral("mean")).isDouble()) {
        mean = m.value(QStringLiteral("mean")).toDouble();
        const double half = m.value(QStringLiteral("ci95")).toDouble(0.0);
        low = mean - half;
        high = mean + half;
      }
    }
    if (!std::isfinite(mean)) continue;  // not defined at this point
    series.x.push_back(x);
    series.y.push_back(mean);
    series.below.push_back(mean - low);
    series.above.push_back(high - mean);
  }
  if (known.find(metric) == known.end()) {
    QStringList names(known.begin(), known.end());
    throw FigureError(QStringLiteral("--metric \"%1\": no point of the report has it; it has: %2")
                          .arg(metric, names.join(QStringLiteral(", ")))
                          .toStdString());
  }

  plot_ = std::make_unique<QCustomPlot>();
  plot_->resize(options.width, options.height);
  plot_->plotLayout()->insertRow(0);
  plot_->plotLayout()->addElement(
      0, 0,
      new QCPTextElement(plot_.get(),
                         QStringLiteral("%1 — %2 (%3)")
                             .arg(study.value(QStringLiteral("name")).toString(), metric,
                                  rate ? QStringLiteral("rate and 95 % Wilson interval")
                                       : QStringLiteral("mean and 95 % interval")),
                         [] {
                           QFont font;
                           font.setBold(true);
                           return font;
                         }()));
  static const QColor palette[] = {QColor(31, 119, 180), QColor(214, 39, 40),
                                   QColor(44, 160, 44),  QColor(148, 103, 189),
                                   QColor(255, 127, 14), QColor(23, 190, 207)};
  const int count = static_cast<int>(order.size());
  for (int s = 0; s < count; ++s) {
    const Series& series = byScenario[order[static_cast<std::size_t>(s)]];
    const QColor colour = palette[s % 6];
    // Several scenarios at the same x side by side.
    const double spread = onlyKey.isEmpty() ? 0.08 : 0.0;
    QVector<double> x = series.x;
    for (double& v : x) v += spread * (s - 0.5 * (count - 1));
    QCPGraph* graph = plot_->addGraph();
    graph->setData(x, series.y, true);
    graph->setName(order[static_cast<std::size_t>(s)]);
    graph->setPen(QPen(colour, 1.5));
    graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, colour, colour, 7));
    auto* bars = new QCPErrorBars(plot_->xAxis, plot_->yAxis);
    bars->setDataPlottable(graph);
    bars->setData(series.below, series.above);
    bars->setPen(QPen(colour, 1.2));
    bars->removeFromLegend();
    ++series_;
  }
  plot_->legend->setVisible(count > 0);
  plot_->xAxis->setLabel(onlyKey.isEmpty() ? QStringLiteral("grid point") : onlyKey);
  if (onlyKey.isEmpty()) plot_->xAxis->setTicker(ticker);
  plot_->yAxis->setLabel(metric);
  plot_->rescaleAxes();
  const auto pad = [](QCPAxis* axis) {
    const QCPRange r = axis->range();
    const double margin = r.size() > 0.0 ? 0.08 * r.size() : 0.5;
    axis->setRange(r.lower - margin, r.upper + margin);
  };
  if (onlyKey.isEmpty()) {
    // Grid points as categories: half a category either side, so that the first and the last
    // point and their labels stand inside the plot like the others.
    int categories = 0;
    for (const auto& [name, seen] : pointsSeen) categories = std::max(categories, seen);
    plot_->xAxis->setRange(-0.5, std::max(categories, 1) - 0.5);
  } else {
    pad(plot_->xAxis);
  }
  pad(plot_->yAxis);
  // The legend in a row of its own under the title, where it covers no point.
  if (count > 0) {
    plot_->axisRect()->insetLayout()->take(plot_->legend);
    plot_->plotLayout()->insertRow(1);
    plot_->plotLayout()->addElement(1, 0, plot_->legend);
    plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    plot_->plotLayout()->setRowStretchFactor(1, 0.001);
    plot_->legend->setMargins(QMargins(6, 2, 6, 2));
  }
  plot_->replot();
}

bool SweepFigure::exportTo(const QString& path, QString* error) {
  plot_->replot();
  return exportPlot(*plot_, path, QStringLiteral("Handover Studio study sweep"), error);
}

namespace {

// The command's options (--help is generated from them).
const app::CommandSpec& figureCommand() {
  static const app::CommandSpec spec{
      QStringLiteral("--figure"),
      {QStringLiteral("--figure forces|handover|slip --recording FILE.csv --out F [--from S]"),
       QStringLiteral("    [--to S] [--size WxH]"),
       QStringLiteral("--figure sweep --study-report R.json --metric K --out F [--size WxH]")},
      QStringLiteral("Draws a figure offscreen. forces: forces and torque with the thresholds and "
                     "the state band (Figures 7, 10, 14), the whole run; handover: the same "
                     "around the physical handover, 1.5 s either side of the first release cue "
                     "(Figure 8); slip: the slip velocity with its thresholds; sweep: a study "
                     "report's metric K (a metric key, or success_rate) with its 95 % interval "
                     "over the grid, one series per scenario."),
      {{QStringLiteral("figure"), QStringLiteral("KIND"),
        QStringLiteral("forces, handover, slip or sweep")},
       {QStringLiteral("recording"), QStringLiteral("FILE.csv"),
        QStringLiteral("the recorded run (forces, handover, slip)")},
       {QStringLiteral("study-report"), QStringLiteral("R.json"),
        QStringLiteral("a study's report (sweep)")},
       {QStringLiteral("metric"), QStringLiteral("K"), QStringLiteral("the metric swept (sweep)")},
       {QStringLiteral("out"), QStringLiteral("F"), QStringLiteral(".png, .pdf or .svg")},
       {QStringLiteral("from"), QStringLiteral("S"), QStringLiteral("the first second shown")},
       {QStringLiteral("to"), QStringLiteral("S"), QStringLiteral("the last second shown")},
       {QStringLiteral("size"), QStringLiteral("WxH"),
        QStringLiteral("the figure in pixels (default 1400x800)")}},
      0,
      QStringLiteral("exit status: 0 drawn (the file's path is printed), 2 usage error or an "
                     "unreadable input\n")};
  return spec;
}

}  // namespace

void printFigureUsage(std::ostream& out) {
  app::printCommandHelp(figureCommand(), out);
}

int runFigureCommand(const QStringList& arguments, std::ostream& out, std::ostream& err) {
  if (app::asksForHelp(arguments)) {
    printFigureUsage(out);
    return 0;
  }
  try {
    const app::ParsedCommand command = app::parseCommand(figureCommand(), arguments);
    std::optional<FigureKind> kind;
    FigureOptions options;
    if (command.isSet(QStringLiteral("figure"))) {
      const QString name = command.text(QStringLiteral("figure"));
      kind = figureKindFromName(name);
      if (!kind) {
        throw FigureError((QStringLiteral("--figure \"") + name +
                           QStringLiteral("\": allowed forces, handover, slip, sweep"))
                              .toStdString());
      }
    }
    const QString recording = command.text(QStringLiteral("recording"));
    const QString report = command.text(QStringLiteral("study-report"));
    const QString metric = command.text(QStringLiteral("metric"));
    const QString output = command.text(QStringLiteral("out"));
    // Seconds of the run: any finite time (a window outside the run draws an empty figure).
    constexpr double kLongestRun = 1e9;
    if (command.isSet(QStringLiteral("from"))) {
      options.from = command.number(QStringLiteral("from"), 0.0, -kLongestRun, kLongestRun);
    }
    if (command.isSet(QStringLiteral("to"))) {
      options.to = command.number(QStringLiteral("to"), 0.0, -kLongestRun, kLongestRun);
    }
    if (command.isSet(QStringLiteral("size"))) {
      const QString size = command.text(QStringLiteral("size"));
      const QStringList parts = size.split(QLatin1Char('x'));
      bool okW = false;
      bool okH = false;
      const int w = parts.size() == 2 ? parts[0].toInt(&okW) : 0;
      const int h = parts.size() == 2 ? parts[1].toInt(&okH) : 0;
      if (!okW || !okH || w < 200 || h < 150 || w > 8000 || h > 8000) {
        throw FigureError((QStringLiteral("--size \"") + size +
                           QStringLiteral("\": WxH with 200 ≤ W ≤ 8000, 150 ≤ H ≤ 8000"))
                              .toStdString());
      }
      options.width = w;
      options.height = h;
    }
    if (!kind) throw FigureError("--figure needs a kind: forces, handover, slip or sweep");
    if (output.isEmpty()) throw FigureError("--figure needs --out FILE (.png, .pdf or .svg)");
    QString error;
    bool ok = false;
    if (*kind == FigureKind::Sweep) {
      if (report.isEmpty() || metric.isEmpty()) {
        throw FigureError("--figure sweep needs --study-report R.json and --metric K");
      }
      SweepFigure figure(app::readJsonObjectFile(report), metric, options);
      ok = figure.exportTo(output, &error);
    } else {
      if (recording.isEmpty()) throw FigureError("--figure needs --recording FILE.csv");
      RecordingFigure figure(*kind, recording, options);
      ok = figure.exportTo(output, &error);
    }
    if (!ok) throw FigureError(error.toStdString());
    out << output.toStdString() << "\n";
    return 0;
  } catch (const std::exception& e) {
    err << "handover-studio: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace handover::ui
