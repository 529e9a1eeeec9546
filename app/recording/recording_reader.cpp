// Reading a recording: the sidecar first (it gives the robot count and so the expected header),
// then the CSV line by line (line ends "\n" or "\r\n") with a check of every cell.
#include "app/recording/recording_reader.hpp"

#include <QFile>
#include <QJsonDocument>
#include <QJsonParseError>
#include <cmath>
#include <cstring>

namespace handover::app {
namespace {

[[noreturn]] void failLine(const QString& file, int line, const std::string& what) {
  throwRecordingError(file, "line " + std::to_string(line) + ": " + what);
}

QByteArray readAll(const QString& path, const char* what) {
  QFile file(path);
  if (!file.exists()) throwRecordingError(path, std::string(what) + " not found");
  if (!file.open(QIODevice::ReadOnly)) {
    throwRecordingError(
        path, std::string(what) + " cannot be read (" + file.errorString().toStdString() + ")");
  }
  return file.readAll();
}

Sidecar loadSidecar(const QString& path, const QString& csvPath) {
  QFile file(path);
  if (!file.exists()) {
    throwRecordingError(
        path, "recording sidecar not found (expected beside " + csvPath.toStdString() + ")");
  }
  const QByteArray bytes = readAll(path, "recording sidecar");
  QJsonParseError error{};
  const QJsonDocument document = QJsonDocument::fromJson(bytes, &error);
  if (error.error != QJsonParseError::NoError) {
    throwRecordingError(path, "recording sidecar is not valid JSON at character " +
                                  std::to_string(error.offset) + ": " +
                                  error.errorString().toStdString());
  }
  if (!document.isObject())
    throwRecordingError(path, "recording sidecar: the top level must be a JSON object");
  return parseSidecar(document.object(), path);
}

std::string shortCell(const char* begin, const char* end) {
  std::string cell(begin, end);
  if (cell.size() > 40) cell = cell.substr(0, 40) + "…";
  return cell;
}

}  // namespace

std::vector<RecordedEvent> Recording::transitions() const {
  std::vector<RecordedEvent> out;
  for (const RecordedEvent& e : sidecar.events) {
    if (e.kind == RuntimeEvent::Kind::Transition) out.push_back(e);
  }
  return out;
}

Recording readRecording(const QString& csvPath) {
  Recording recording;
  recording.csvPath = csvPath;
  recording.sidecarPath = sidecarPathFor(csvPath);
  const QByteArray bytes = readAll(csvPath, "recording CSV");
  recording.sidecar = loadSidecar(recording.sidecarPath, csvPath);
  const RunMetadata& metadata = recording.sidecar.metadata;

  const std::vector<TelemetryColumn> columns = telemetryColumns(metadata.robotCount);
  const std::vector<std::string> expected = csvHeaderCells(columns);

  const char* data = bytes.constData();
  const char* const end = data + bytes.size();
  int lineNumber = 0;
  auto nextLine = [&](const char*& lineBegin, const char*& lineEnd, bool& terminated) {
    lineBegin = data;
    const void* newline = std::memchr(data, '\n', static_cast<std::size_t>(end - data));
    terminated = newline != nullptr;
    lineEnd = terminated ? static_cast<const char*>(newline) : end;
    data = terminated ? lineEnd + 1 : end;
    // "\r\n" (a file passed through a Windows tool) reads as "\n". Only a line with its "\n" is
    // complete: one cut off after its "\r" is still a truncated line.
    if (terminated && lineEnd > lineBegin && lineEnd[-1] == '\r') --lineEnd;
    ++lineNumber;
  };

  // Header.
  const char* lineBegin = nullptr;
  const char* lineEnd = nullptr;
  bool terminated = false;
  if (data == end) throwRecordingError(csvPath, "line 1: empty file (no header)");
  nextLine(lineBegin, lineEnd, terminated);
  if (!terminated) throwRecordingError(csvPath, "line 1: the header is cut off (no line end)");
  // The column of each cell: the expected ones in order, where a recording made before a column
  // was added lacks it (recordingColumnAddedLater): such a column reads as its default.
  std::vector<std::size_t> cellColumns;
  std::vector<std::string> missing;
  {
    std::size_t index = 0;
    const char* cell = lineBegin;
    while (true) {
      const char* comma = static_cast<const char*>(
          std::memchr(cell, ',', static_cast<std::size_t>(lineEnd - cell)));
      const char* cellEnd = comma != nullptr ? comma : lineEnd;
      const std::string name(cell, cellEnd);
      while (index < expected.size() && name != expected[index] &&
             recordingColumnAddedLater(columns[index].name)) {
        missing.push_back(columns[index].name);
        ++index;
      }
      if (index >= expected.size()) {
        failLine(csvPath, 1,
                 "header does not match the sidecar (robot_count " +
                     std::to_string(metadata.robotCount) + "): unexpected extra column " +
                     std::to_string(index + 1) + " \"" + name + "\"; expected " +
                     std::to_string(expected.size()) + " columns");
      }
      if (name != expected[index]) {
        failLine(csvPath, 1,
                 "header does not match the sidecar (robot_count " +
                     std::to_string(metadata.robotCount) + "): column " +
                     std::to_string(index + 1) + " is \"" + name + "\", expected \"" +
                     expected[index] + "\"");
      }
      cellColumns.push_back(index);
      ++index;
      if (comma == nullptr) break;
      cell = comma + 1;
    }
    while (index < expected.size() && recordingColumnAddedLater(columns[index].name)) {
      missing.push_back(columns[index].name);
      ++index;
    }
    if (index != expected.size()) {
      failLine(csvPath, 1,
               "header does not match the sidecar: " + std::to_string(index) +
                   " columns, expected " + std::to_string(expected.size()) + " (next: \"" +
                   expected[index] + "\")");
    }
  }

  // Rows.
  recording.records.reserve(recording.sidecar.summary.rowsWritten);
  while (data < end) {
    nextLine(lineBegin, lineEnd, terminated);
    if (!terminated) {
      // Cut off mid-row by a crash: whatever it holds, it is not a complete row.
      recording.truncated = true;
      recording.truncatedLine = lineNumber;
      recording.warnings.push_back("line " + std::to_string(lineNumber) +
                                   ": last row cut off mid-line (not loaded); the recording "
                                   "ends at the last complete row, line " +
                                   std::to_string(lineNumber - 1));
      break;
    }
    TelemetryRecord record;
    record.robotCount = static_cast<std::uint8_t>(metadata.robotCount);
    const char* cell = lineBegin;
    std::size_t index = 0;
    while (true) {
      const char* comma = static_cast<const char*>(
          std::memchr(cell, ',', static_cast<std::size_t>(lineEnd - cell)));
      const char* cellEnd = comma != nullptr ? comma : lineEnd;
      if (index >= cellColumns.size()) {
        std::size_t count = cellColumns.size() + 1;
        for (const char* p = cellEnd; p < lineEnd; ++p) count += *p == ',' ? 1 : 0;
        failLine(csvPath, lineNumber,
                 "wrong column count: " + std::to_string(count) + " cells, expected " +
                     std::to_string(cellColumns.size()));
      }
      const std::size_t columnIndex = cellColumns[index];
      const TelemetryColumn& column = columns[columnIndex];
      double value = 0.0;
      if (!parseCsvNumber(cell, cellEnd, value)) {
        failLine(csvPath, lineNumber,
                 "column " + std::to_string(index + 1) + " (" + column.name + "): \"" +
                     shortCell(cell, cellEnd) + "\" is not a number");
      }
      const int robot = column.robot < 0 ? 0 : column.robot;
      column.write(record, robot, value);
      const double stored = column.read(record, robot);
      const bool same = stored == value || (std::isnan(stored) && std::isnan(value));
      if (!same) {
        failLine(csvPath, lineNumber,
                 "column " + std::to_string(index + 1) + " (" + column.name + "): value " +
                     shortCell(cell, cellEnd) + " does not fit the field (integer/flag)");
      }
      ++index;
      if (comma == nullptr) break;
      cell = comma + 1;
    }
    if (index != cellColumns.size()) {
      failLine(csvPath, lineNumber,
               "wrong column count: " + std::to_string(index) + " cells, expected " +
                   std::to_string(cellColumns.size()));
    }
    recording.records.push_back(record);
  }

  if (!missing.empty()) {
    std::string names;
    for (const std::string& name : missing) names += (names.empty() ? "" : ", ") + name;
    recording.warnings.push_back("made before the columns " + names + " existed: they read as 0");
  }
  const RecordingSummary& summary = recording.sidecar.summary;
  if (!summary.complete) {
    recording.warnings.push_back(
        "the sidecar is not final (the recorder did not finish: crash or still running); events "
        "may be missing");
  } else if (recording.records.size() != summary.rowsWritten) {
    recording.warnings.push_back("the sidecar reports " + std::to_string(summary.rowsWritten) +
                                 " rows, the CSV holds " +
                                 std::to_string(recording.records.size()));
  }
  if (summary.complete && !summary.endedNormally) {
    recording.warnings.push_back("the run did not end normally");
  }
  if (summary.droppedRows > 0) {
    recording.warnings.push_back(std::to_string(summary.droppedRows) +
                                 " rows were dropped by the recorder (ring full)");
  }
  return recording;
}

}  // namespace handover::app
