// Loading a recording back (CSV + sidecar, format in recording_format.hpp): one TelemetryRecord
// per row, the events, the parameters and the run's metadata. Damaged files give a RecordingError
// naming the file, the line and what is wrong; a last row cut mid-line (a crash) is dropped and
// reported instead. Lines may end in "\n" or "\r\n" (a CSV that went through a Windows tool).
#pragma once

#include <QString>
#include <cstdint>
#include <string>
#include <vector>

#include "app/recording/recording_format.hpp"
#include "app/runtime/telemetry.hpp"

namespace handover::app {

struct Recording {
  QString csvPath;
  QString sidecarPath;
  Sidecar sidecar;  // metadata (parameters, robots, task…), events, summary, versions
  std::vector<TelemetryRecord> records;
  // The last line had no line end (the writer was cut off mid-row): it was not loaded.
  bool truncated = false;
  int truncatedLine = 0;  // its line number (1-based) when truncated
  // Readable notes about the recording's state (truncation, incomplete sidecar, drops).
  std::vector<std::string> warnings;

  const RunMetadata& metadata() const { return sidecar.metadata; }
  const std::vector<RecordedEvent>& events() const { return sidecar.events; }
  const core::ControlParameters& parameters() const { return sidecar.metadata.parameters; }
  // Only the transitions, in order.
  std::vector<RecordedEvent> transitions() const;
};

// Throws RecordingError: missing or unreadable CSV or sidecar, a malformed sidecar (JSON syntax,
// missing key, wrong type), a header that does not match the sidecar's robot count (names the
// first differing column), a row in the middle with the wrong column count, an empty or
// non-numeric cell, or a value that does not fit its field (names line and column).
Recording readRecording(const QString& csvPath);

}  // namespace handover::app
