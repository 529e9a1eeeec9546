// BatchPanel: the controls, the summary text, the histogram and the runs table.
#include "ui/panels/batch_panel.hpp"

#include <qcustomplot.h>

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <thread>

namespace handover::ui {
namespace {

constexpr int kBins = 10;

// The docs/method.md §8 figures worth a histogram: latencies, times, grip forces, slip and the
// object's place in the fingers.
bool histogramFigure(const std::string& key) {
  return key.find("latency") != std::string::npos || key.find("grip") != std::string::npos ||
         key.find("time") != std::string::npos || key.find("slip") != std::string::npos ||
         key.find("slide") != std::string::npos || key.find("turn") != std::string::npos;
}

// The largest of a run's figures whose keys end so (over its phases and robots), 0 when none.
double largestOf(const app::RunResult& run, const std::string& suffix) {
  double largest = 0.0;
  for (const app::MetricValue& m : run.metrics) {
    if (m.key.size() >= suffix.size() &&
        m.key.compare(m.key.size() - suffix.size(), suffix.size(), suffix) == 0 &&
        std::isfinite(m.value)) {
      largest = std::max(largest, m.value);
    }
  }
  return largest;
}

QString outcomeText(const app::RunResult& run) {
  if (run.success) return QStringLiteral("success");
  const char* kind = app::failureKindName(run.failure);
  return QStringLiteral("failure: %1").arg(QString::fromLatin1(kind != nullptr ? kind : "?"));
}

}  // namespace

BatchPanel::BatchPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* controls = new QHBoxLayout;
  seeds_ = new QSpinBox(this);
  seeds_->setObjectName(QStringLiteral("batchSeeds"));
  seeds_->setRange(1, 1000);
  seeds_->setValue(10);
  seeds_->setToolTip(
      QStringLiteral("Runs with seeds S, S+1, …; the partner's timing is "
                     "randomised (as the headless --seeds N)"));
  jobs_ = new QSpinBox(this);
  jobs_->setObjectName(QStringLiteral("batchJobs"));
  jobs_->setRange(1, 8);
  jobs_->setValue(2);
  jobs_->setToolTip(QStringLiteral("Runs at the same time (--jobs J); this machine has %1 cores")
                        .arg(std::max(1u, std::thread::hardware_concurrency())));
  run_ = new QPushButton(QStringLiteral("Run batch"), this);
  run_->setObjectName(QStringLiteral("batchRun"));
  run_->setToolTip(
      QStringLiteral("Run the selected scenario with these seeds as fast as possible, "
                     "each run recorded"));
  cancel_ = new QPushButton(QStringLiteral("Cancel"), this);
  cancel_->setObjectName(QStringLiteral("batchCancel"));
  cancel_->setToolTip(
      QStringLiteral("No new run starts; the runs in progress finish and every "
                     "finished run is kept"));
  save_ = new QPushButton(QStringLiteral("Save report…"), this);
  save_->setObjectName(QStringLiteral("batchSave"));
  save_->setToolTip(QStringLiteral("The headless --report JSON of this batch"));
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("batchProgress"));
  progress_->setFormat(QStringLiteral("%v / %m runs"));
  progress_->setValue(0);
  controls->addWidget(new QLabel(QStringLiteral("Seeds"), this));
  controls->addWidget(seeds_);
  controls->addWidget(new QLabel(QStringLiteral("Jobs"), this));
  controls->addWidget(jobs_);
  controls->addWidget(run_);
  controls->addWidget(cancel_);
  controls->addWidget(progress_, 1);
  controls->addWidget(save_);
  layout->addLayout(controls);

  summary_ = new QLabel(QStringLiteral("No batch yet."), this);
  summary_->setObjectName(QStringLiteral("batchSummary"));
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(summary_);

  auto* body = new QHBoxLayout;
  auto* left = new QVBoxLayout;
  metric_ = new QComboBox(this);
  metric_->setObjectName(QStringLiteral("batchMetric"));
  metric_->setToolTip(QStringLiteral("The figure the histogram shows (docs/method.md §8)"));
  histogram_ = new QCustomPlot(this);
  histogram_->setObjectName(QStringLiteral("batchHistogram"));
  histogram_->setMinimumSize(280, 160);
  bars_ = new QCPBars(histogram_->xAxis, histogram_->yAxis);
  bars_->setBrush(QColor(0, 114, 178, 160));
  bars_->setPen(QPen(QColor(0, 80, 130)));
  histogram_->yAxis->setLabel(QStringLiteral("runs"));
  left->addWidget(metric_);
  left->addWidget(histogram_, 1);
  runs_ = new QTableWidget(0, kRecordingColumn + 1, this);
  runs_->setObjectName(QStringLiteral("batchRuns"));
  runs_->setHorizontalHeaderLabels(
      {QStringLiteral("seed"), QStringLiteral("outcome"), QStringLiteral("task time [s]"),
       QStringLiteral("grip under f_nLS [s]"), QStringLiteral("slide [mm]"),
       QStringLiteral("turn in receiver [rad]"), QStringLiteral("recording")});
  runs_->horizontalHeaderItem(kGripDeficitColumn)
      ->setToolTip(
          QStringLiteral("Time the grip reference stayed under the estimate's f_nLS past the grip "
                         "loop's 50 ms lag, with both fingers on the object (0: the grip never "
                         "lagged the load)"));
  runs_->horizontalHeaderItem(kSlideColumn)
      ->setToolTip(
          QStringLiteral("How far the object slid in the fingers while it was not being released "
                         "(the simulated world's truth)"));
  runs_->horizontalHeaderItem(kReceivedTurnColumn)
      ->setToolTip(QStringLiteral(
          "How far the object turned in the receiving robot's fingers after the giver let go "
          "(the simulated world's truth); 0.087 rad or more fails the run as turned_in_receiver"));
  runs_->horizontalHeader()->setStretchLastSection(true);
  runs_->resizeColumnsToContents();  // the headers readable before the first batch
  runs_->verticalHeader()->setVisible(false);
  runs_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  runs_->setSelectionBehavior(QAbstractItemView::SelectRows);
  runs_->setToolTip(QStringLiteral("Double-click a run to open its recording"));
  body->addLayout(left, 1);
  body->addWidget(runs_, 1);
  layout->addLayout(body, 1);

  connect(run_, &QPushButton::clicked, this,
          [this] { emit runRequested(seeds_->value(), jobs_->value()); });
  connect(cancel_, &QPushButton::clicked, this, &BatchPanel::cancelRequested);
  connect(save_, &QPushButton::clicked, this, &BatchPanel::saveRequested);
  connect(metric_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int) { drawHistogram(); });
  connect(runs_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
    const QTableWidgetItem* item = runs_->item(row, kRecordingColumn);
    if (item != nullptr && !item->text().isEmpty()) emit openRunRequested(item->text());
  });
  setRunning(false);
  save_->setEnabled(false);
}

void BatchPanel::setRunning(bool running) {
  run_->setEnabled(!running);
  cancel_->setEnabled(running);
  seeds_->setEnabled(!running);
  jobs_->setEnabled(!running);
}

void BatchPanel::setProgress(int finished, int total) {
  progress_->setMaximum(std::max(1, total));
  progress_->setValue(finished);
}

void BatchPanel::showError(const QString& text) {
  summary_->setText(QStringLiteral("<span style='color:#7a1010'>the batch stopped: %1</span>")
                        .arg(text.toHtmlEscaped()));
}

void BatchPanel::showResult(const app::SeedBatchResult& result) {
  const int n = static_cast<int>(result.runs.size());
  QStringList failures;
  for (const auto& [kind, count] : result.failures) {
    failures << QStringLiteral("%1 %2").arg(QString::fromStdString(kind)).arg(count);
  }
  summary_->setText(
      QStringLiteral("<b>%1/%2 successes</b> (%3 %, 95 % interval %4–%5 %)%6 · failures: %7"
                     "<br>%8")
          .arg(result.successes)
          .arg(n)
          .arg(100.0 * result.successRate, 0, 'f', 1)
          .arg(100.0 * result.successRateLow, 0, 'f', 1)
          .arg(100.0 * result.successRateHigh, 0, 'f', 1)
          .arg(result.cancelled ? QStringLiteral(" — cancelled, the finished runs kept")
                                : QString())
          .arg(failures.isEmpty() ? QStringLiteral("none") : failures.join(QStringLiteral(", ")))
          .arg(QString::fromStdString(app::objectKeptText(result.objectKept)).toHtmlEscaped()));
  save_->setEnabled(true);
  shown_ = result.runs;
  const QString previous = metric_->currentText();
  metric_->blockSignals(true);
  metric_->clear();
  for (const app::MetricSummary& m : result.metrics) {
    if (histogramFigure(m.key)) metric_->addItem(QString::fromStdString(m.key));
  }
  const int keep = metric_->findText(previous);
  metric_->setCurrentIndex(keep >= 0 ? keep : 0);
  metric_->blockSignals(false);
  runs_->setRowCount(n);
  for (int i = 0; i < n; ++i) {
    const app::RunResult& run = result.runs[static_cast<std::size_t>(i)];
    runs_->setItem(i, 0, new QTableWidgetItem(QString::number(run.seed)));
    runs_->setItem(i, 1, new QTableWidgetItem(outcomeText(run)));
    runs_->setItem(i, 2, new QTableWidgetItem(QString::number(run.simulatedTime, 'f', 2)));
    runs_->setItem(
        i, kGripDeficitColumn,
        new QTableWidgetItem(QString::number(largestOf(run, ".grip_deficit_time_s"), 'f', 3)));
    runs_->setItem(i, kSlideColumn,
                   new QTableWidgetItem(QString::number(
                       1000.0 * largestOf(run, ".slide_outside_release_m"), 'f', 2)));
    runs_->setItem(i, kReceivedTurnColumn,
                   new QTableWidgetItem(QString::number(
                       largestOf(run, ".receiver.turn_after_release_rad"), 'f', 3)));
    runs_->setItem(i, kRecordingColumn,
                   new QTableWidgetItem(QString::fromStdString(run.recording)));
  }
  runs_->resizeColumnsToContents();
  drawHistogram();
}

void BatchPanel::chooseMetric(const QString& key) {
  const int index = metric_->findText(key);
  if (index >= 0) metric_->setCurrentIndex(index);
}

QString BatchPanel::metric() const {
  return metric_->currentText();
}

QStringList BatchPanel::metrics() const {
  QStringList keys;
  for (int i = 0; i < metric_->count(); ++i) keys << metric_->itemText(i);
  return keys;
}

int BatchPanel::histogramSamples() const {
  return samples_;
}

QString BatchPanel::summaryText() const {
  return summary_->text();
}

void BatchPanel::drawHistogram() {
  const std::string key = metric_->currentText().toStdString();
  std::vector<double> values;
  for (const app::RunResult& run : shown_) {
    for (const app::MetricValue& m : run.metrics) {
      if (m.key == key && std::isfinite(m.value)) values.push_back(m.value);
    }
  }
  samples_ = static_cast<int>(values.size());
  QVector<double> centres;
  QVector<double> counts;
  double width = 1.0;
  if (!values.empty()) {
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    const double low = *lo;
    const double span = std::max(*hi - low, std::max(1e-9, std::abs(low) * 1e-3));
    width = span / kBins;
    counts.fill(0.0, kBins);
    for (const double v : values) {
      const int bin = std::clamp(static_cast<int>((v - low) / width), 0, kBins - 1);
      counts[bin] += 1.0;
    }
    for (int b = 0; b < kBins; ++b) centres << low + (b + 0.5) * width;
  }
  bars_->setWidth(width * 0.9);
  bars_->setData(centres, counts);
  histogram_->xAxis->setLabel(metric_->currentText());
  histogram_->rescaleAxes();
  histogram_->yAxis->setRangeLower(0.0);
  histogram_->yAxis->setRangeUpper(std::max(1.0, histogram_->yAxis->range().upper * 1.15));
  histogram_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace handover::ui
