// BatchController: the batch thread, its progress and result delivered to the GUI thread.
#include "ui/model/batch_controller.hpp"

#include <QJsonDocument>
#include <QMetaObject>
#include <QSaveFile>
#include <exception>

namespace handover::ui {

BatchController::BatchController(QObject* parent) : QObject(parent) {}

BatchController::~BatchController() {
  cancel_ = true;
  join();
}

void BatchController::join() {
  if (thread_.joinable()) thread_.join();
}

std::optional<QString> BatchController::start(app::SeedBatchOptions options,
                                              QJsonObject parameterJson) {
  if (running_) return QStringLiteral("a batch is already running; cancel it first");
  if (options.seeds < 1) return QStringLiteral("seeds must be at least 1");
  join();  // the previous batch's thread has delivered its result
  recordings_ = std::make_unique<QTemporaryDir>();
  if (!recordings_->isValid()) {
    return QStringLiteral("no temporary folder for the batch's recordings: %1")
        .arg(recordings_->errorString());
  }
  options.recordFolder = recordings_->path();
  options_ = options;
  parameterJson_ = std::move(parameterJson);
  cancel_ = false;
  running_ = true;
  finished_ = 0;
  total_ = options.seeds;
  result_.reset();
  error_.clear();
  thread_ = std::thread([this, options] {
    auto result = std::make_shared<app::SeedBatchResult>();
    auto error = std::make_shared<QString>();
    try {
      const auto curves =
          std::make_shared<const core::LimitSurfaceCurves>(options.parameters.pressureExponent);
      *result = app::runSeedBatch(
          options, curves,
          [this](const app::SeedBatchProgress& p) {
            const int finished = p.finished;
            const int total = p.total;
            QMetaObject::invokeMethod(
                this,
                [this, finished, total] {
                  finished_ = finished;
                  emit progressed(finished, total);
                },
                Qt::QueuedConnection);
          },
          &cancel_);
    } catch (const std::exception& e) {
      *error = QString::fromUtf8(e.what());
    }
    QMetaObject::invokeMethod(
        this,
        [this, result, error] {
          running_ = false;
          error_ = *error;
          if (error_.isEmpty()) result_ = std::move(*result);
          emit batchFinished();
        },
        Qt::QueuedConnection);
  });
  return std::nullopt;
}

void BatchController::cancel() {
  cancel_ = true;
}

std::optional<QString> BatchController::saveReport(const QString& path) const {
  if (!result_) return QStringLiteral("no finished batch to save");
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    return QStringLiteral("%1: cannot be written: %2").arg(path, file.errorString());
  }
  const QByteArray text =
      QJsonDocument(app::seedBatchReport(options_, *result_, parameterJson_)).toJson();
  if (file.write(text) != text.size() || !file.commit()) {
    return QStringLiteral("%1: cannot be written: %2").arg(path, file.errorString());
  }
  return std::nullopt;
}

}  // namespace handover::ui
