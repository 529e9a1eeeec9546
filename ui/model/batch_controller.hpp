// Seed batches from the window (no widgets): N seeds of the current scenario run in a
// background thread exactly as the headless `--seeds N --jobs J` runs them (app/headless/
// seed_batch), each run recorded so it can be opened; progress arrives as a queued signal, Cancel
// lets the runs in progress finish and keeps every finished run; the report saves as the
// headless JSON.
#pragma once

#include <QJsonObject>
#include <QObject>
#include <QString>
#include <QTemporaryDir>
#include <atomic>
#include <memory>
#include <optional>
#include <thread>

#include "app/headless/seed_batch.hpp"

namespace handover::ui {

class BatchController : public QObject {
  Q_OBJECT

 public:
  explicit BatchController(QObject* parent = nullptr);
  ~BatchController() override;

  // Starts a batch (refused with a message while one runs). `parameterJson` is what the report
  // lists as the parameters.
  std::optional<QString> start(app::SeedBatchOptions options, QJsonObject parameterJson);
  void cancel();
  bool running() const { return running_; }
  int finished() const { return finished_; }
  int total() const { return total_; }
  // The last finished batch (nullptr: none yet).
  const app::SeedBatchResult* result() const { return result_ ? &*result_ : nullptr; }
  QString error() const { return error_; }
  // Writes the headless JSON report of the last batch; the message when it cannot.
  std::optional<QString> saveReport(const QString& path) const;

 signals:
  void progressed(int finished, int total);
  void batchFinished();

 private:
  void join();

  std::thread thread_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;
  int finished_ = 0;
  int total_ = 0;
  app::SeedBatchOptions options_;
  QJsonObject parameterJson_;
  std::unique_ptr<QTemporaryDir> recordings_;  // the runs' recordings live as long as the batch
  std::optional<app::SeedBatchResult> result_;
  QString error_;
};

}  // namespace handover::ui
