// Writing a recording: CSV rows through a large stdio buffer flushed every flushInterval of
// recorded time, and the sidecar through QSaveFile (temporary file, then rename).
#include "app/recording/recording_writer.hpp"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>
#include <cerrno>
#include <cstring>

namespace handover::app {
namespace {

// Big enough for 0.25 s of rows at 2 kHz with two robots, so rows reach the file in whole-row
// flushes (a row cut by a crash can still happen when the buffer overflows; the reader copes).
constexpr std::size_t kCsvBufferSize = 2 << 20;

}  // namespace

RecordingWriter::RecordingWriter(const QString& csvPath, RunMetadata metadata,
                                 RecordingWriterOptions options)
    : csvPath_(csvPath), metadata_(std::move(metadata)), options_(options) {
  if (metadata_.robotCount < 1 || metadata_.robotCount > kMaxRobots) {
    throwRecordingError(csvPath_, "robot count " + std::to_string(metadata_.robotCount) +
                                      " is not in [1, " + std::to_string(kMaxRobots) + "]");
  }
  if (static_cast<int>(metadata_.robots.size()) != metadata_.robotCount) {
    throwRecordingError(csvPath_, "run metadata lists " + std::to_string(metadata_.robots.size()) +
                                      " robots for a robot count of " +
                                      std::to_string(metadata_.robotCount));
  }
  columns_ = telemetryColumns(metadata_.robotCount);
  csv_ = std::fopen(QFile::encodeName(csvPath_).constData(), "wb");
  if (csv_ == nullptr)
    throwRecordingError(csvPath_, std::string("cannot be created (") + std::strerror(errno) + ")");
  csvBuffer_ = std::make_unique<char[]>(kCsvBufferSize);
  std::setvbuf(csv_, csvBuffer_.get(), _IOFBF, kCsvBufferSize);
  line_.reserve(4096);
  const std::vector<std::string> header = csvHeaderCells(columns_);
  std::string text;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i > 0) text += ',';
    text += header[i];
  }
  text += '\n';
  try {
    writeCsv(text);
    if (std::fflush(csv_) != 0)
      throwRecordingError(csvPath_, std::string("write failed: ") + std::strerror(errno));
    writeSidecar();
  } catch (...) {
    std::fclose(csv_);
    csv_ = nullptr;
    throw;
  }
}

RecordingWriter::~RecordingWriter() {
  if (csv_ != nullptr) std::fclose(csv_);  // flushes the rows; the sidecar stays incomplete
}

void RecordingWriter::writeCsv(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), csv_) != text.size()) {
    throwRecordingError(csvPath_, std::string("write failed: ") + std::strerror(errno));
  }
}

void RecordingWriter::append(const TelemetryRecord& record) {
  if (summary_.complete) throwRecordingError(csvPath_, "append after finish()");
  line_.clear();
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i > 0) line_ += ',';
    const TelemetryColumn& column = columns_[i];
    appendCsvNumber(line_, column.read(record, column.robot < 0 ? 0 : column.robot));
  }
  line_ += '\n';
  writeCsv(line_);
  ++summary_.rowsWritten;
  if (!haveFlushTime_) {
    haveFlushTime_ = true;
    lastFlushTime_ = record.time;
  } else if (!(record.time - lastFlushTime_ < options_.flushInterval)) {
    flush();
    lastFlushTime_ = record.time;
  }
}

void RecordingWriter::appendEvent(const RuntimeEvent& event) {
  appendEvent(recordedEvent(event));
}

void RecordingWriter::appendEvent(const RecordedEvent& event) {
  if (summary_.complete) throwRecordingError(csvPath_, "event after finish()");
  events_.push_back(event);
  eventsSinceSidecar_ = true;
}

void RecordingWriter::flush() {
  if (csv_ == nullptr) return;
  if (std::fflush(csv_) != 0)
    throwRecordingError(csvPath_, std::string("write failed: ") + std::strerror(errno));
  if (eventsSinceSidecar_) writeSidecar();
}

void RecordingWriter::finish(bool endedNormally, std::uint64_t droppedRows,
                             std::uint64_t droppedEvents) {
  if (summary_.complete) return;
  summary_.droppedRows = droppedRows;
  summary_.droppedEvents = droppedEvents;
  summary_.endedNormally = endedNormally;
  const int closed = std::fclose(csv_);
  csv_ = nullptr;
  if (closed != 0)
    throwRecordingError(csvPath_, std::string("close failed: ") + std::strerror(errno));
  summary_.complete = true;
  writeSidecar();
}

void RecordingWriter::writeSidecar() {
  const QString path = sidecarPath();
  const QJsonObject json =
      sidecarJson(metadata_, events_, summary_, QFileInfo(csvPath_).fileName());
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    throwRecordingError(path, "cannot be created (" + file.errorString().toStdString() + ")");
  }
  const QByteArray bytes = QJsonDocument(json).toJson(QJsonDocument::Indented);
  if (file.write(bytes) != bytes.size() || !file.commit()) {
    throwRecordingError(path, "write failed (" + file.errorString().toStdString() + ")");
  }
  eventsSinceSidecar_ = false;
}

}  // namespace handover::app
