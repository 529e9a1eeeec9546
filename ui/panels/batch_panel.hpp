// The seed-batch panel: seeds and jobs, Run and Cancel with a progress bar, then the summary —
// success rate with its 95 % interval, failures by kind, a histogram of any docs/method.md §8
// figure (latencies, grip forces, times) and the runs, each of which opens as a recording.
#pragma once

#include <QStringList>
#include <QWidget>

#include "app/headless/seed_batch.hpp"

class QComboBox;
class QCustomPlot;
class QCPBars;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace handover::ui {

class BatchPanel : public QWidget {
  Q_OBJECT

 public:
  // The runs table's columns: seed, outcome, task time, grip under f_nLS, slide, recording.
  static constexpr int kGripDeficitColumn = 3;
  static constexpr int kSlideColumn = 4;
  static constexpr int kReceivedTurnColumn = 5;
  static constexpr int kRecordingColumn = 6;

  explicit BatchPanel(QWidget* parent = nullptr);

  void setRunning(bool running);
  void setProgress(int finished, int total);
  void showResult(const app::SeedBatchResult& result);
  void showError(const QString& text);
  void chooseMetric(const QString& key);
  QString metric() const;
  QStringList metrics() const;
  // Samples in the histogram (the runs where the chosen figure is defined).
  int histogramSamples() const;
  QString summaryText() const;
  QSpinBox* seedsBox() const { return seeds_; }
  QSpinBox* jobsBox() const { return jobs_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QTableWidget* runsTable() const { return runs_; }
  QProgressBar* progressBar() const { return progress_; }

 signals:
  void runRequested(int seeds, int jobs);
  void cancelRequested();
  void saveRequested();
  void openRunRequested(const QString& csvPath);

 private:
  void drawHistogram();

  QSpinBox* seeds_ = nullptr;
  QSpinBox* jobs_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* save_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* summary_ = nullptr;
  QComboBox* metric_ = nullptr;
  QCustomPlot* histogram_ = nullptr;
  QCPBars* bars_ = nullptr;
  QTableWidget* runs_ = nullptr;
  std::vector<app::RunResult> shown_;
  int samples_ = 0;
};

}  // namespace handover::ui
