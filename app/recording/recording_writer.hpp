// Synchronous writer of a recording (CSV rows + JSON sidecar, format in recording_format.hpp):
// the headless runner and the tests append records and events directly; the threaded Recorder
// wraps it. Rows are flushed to the OS every flushInterval of recorded time, so after a crash the
// CSV is readable up to the last flushed row; the sidecar is always replaced atomically.
#pragma once

#include <QString>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/recording/recording_format.hpp"
#include "app/runtime/telemetry.hpp"
#include "app/runtime/tick_task.hpp"

namespace handover::app {

struct RecordingWriterOptions {
  double flushInterval = 0.25;  // s of recorded time (TelemetryRecord::time) between flushes
};

// Usage (headless runner):
//   RecordingWriter writer("run.csv", metadata);     // writes the header and a first sidecar
//   each tick: writer.append(record); each event: writer.appendEvent(event);
//   writer.finish(endedNormally);                      // final sidecar, files complete
// Not thread-safe; every call may do I/O (never call it from the worker tick — use Recorder).
class RecordingWriter {
 public:
  // Creates (truncates) the CSV and writes the header and a sidecar with complete = false.
  // Throws RecordingError when a file cannot be written or the metadata is inconsistent.
  RecordingWriter(const QString& csvPath, RunMetadata metadata,
                  RecordingWriterOptions options = {});
  // Without finish(): flushes the rows and leaves the sidecar with complete = false (as a crash).
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  void append(const TelemetryRecord& record);
  void appendEvent(const RuntimeEvent& event);
  void appendEvent(const RecordedEvent& event);
  // Pushes the buffered rows to the OS and, when events arrived since the last sidecar, rewrites
  // the sidecar (complete = false).
  void flush();
  // Final flush and sidecar (complete = true). Losses of a ring in front of the writer are
  // reported through droppedRows/droppedEvents. Further appends throw.
  void finish(bool endedNormally, std::uint64_t droppedRows = 0, std::uint64_t droppedEvents = 0);

  const QString& csvPath() const { return csvPath_; }
  QString sidecarPath() const { return sidecarPathFor(csvPath_); }
  const RunMetadata& metadata() const { return metadata_; }
  const std::vector<RecordedEvent>& events() const { return events_; }
  std::uint64_t rowsWritten() const { return summary_.rowsWritten; }
  bool finished() const { return summary_.complete; }

 private:
  void writeSidecar();
  void writeCsv(const std::string& text);

  QString csvPath_;
  RunMetadata metadata_;
  RecordingWriterOptions options_;
  std::vector<TelemetryColumn> columns_;
  std::unique_ptr<char[]> csvBuffer_;  // outlives csv_ (stdio buffer)
  std::FILE* csv_ = nullptr;
  std::string line_;
  std::vector<RecordedEvent> events_;
  RecordingSummary summary_;
  bool eventsSinceSidecar_ = false;
  bool haveFlushTime_ = false;
  double lastFlushTime_ = 0.0;
};

}  // namespace handover::app
