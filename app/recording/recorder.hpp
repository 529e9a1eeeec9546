// The threaded recorder (DESIGN.md "Threads"): the worker pushes telemetry records and events into
// two lock-free rings without ever blocking; a recorder thread owned here drains both into a
// RecordingWriter. What a full ring dropped is counted and reported in the sidecar.
#pragma once

#include <QString>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <thread>

#include "app/recording/recording_writer.hpp"
#include "app/runtime/spsc_ring.hpp"
#include "app/runtime/telemetry.hpp"
#include "app/runtime/tick_task.hpp"

namespace handover::app {

struct RecorderOptions {
  std::size_t recordCapacity = 8192;  // telemetry ring (8192 ≈ 16 s at 500 Hz)
  std::size_t eventCapacity = 256;    // event ring
  double flushInterval = 0.25;        // s of recorded time between flushes
  int idleSleepMicroseconds = 2000;   // the recorder thread's pause when both rings are empty
};

// Usage:
//   Recorder recorder("run.csv", metadata);            // files created, header written
//   task.setEventSink(&Recorder::eventSink, &recorder);
//   recorder.start();
//   worker, each tick: recorder.pushRecord(record);    // never blocks
//   recorder.stop(endedNormally);                      // drains, joins, final sidecar
// Or on a worker's own rings (one of its consumers, WorkerOptions::consumers):
//   Recorder recorder("run.csv", metadata, worker.telemetry(1), worker.events(1));
// One producer thread (the worker) and the recorder thread; start/stop from one control thread.
class Recorder {
 public:
  Recorder(const QString& csvPath, RunMetadata metadata, RecorderOptions options = {});
  // Drains rings owned by someone else (they must outlive the recorder); the capacities of
  // `options` are not used.
  Recorder(const QString& csvPath, RunMetadata metadata, SpscRing<TelemetryRecord>& records,
           SpscRing<RuntimeEvent>& events, RecorderOptions options = {});
  // Stops (endedNormally = false) if still running.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  void start();
  // Drains both rings, writes the final sidecar with the drop counts and joins the thread.
  // Rethrows a write error the recorder thread met (the thread stops writing at the first one).
  void stop(bool endedNormally);

  // Producer side (the worker): lock-free, no allocation; false when the ring was full (counted).
  bool pushRecord(const TelemetryRecord& record) noexcept { return records_->push(record); }
  bool pushEvent(const RuntimeEvent& event) noexcept { return events_->push(event); }
  // A TickTask::EventSink: task.setEventSink(&Recorder::eventSink, &recorder).
  static bool eventSink(void* recorder, const RuntimeEvent& event) {
    return static_cast<Recorder*>(recorder)->pushEvent(event);
  }

  std::uint64_t droppedRows() const noexcept { return records_->dropped(); }
  std::uint64_t droppedEvents() const noexcept { return events_->dropped(); }
  bool running() const noexcept { return running_.load(std::memory_order_acquire); }
  const RecordingWriter& writer() const { return *writer_; }

 private:
  void run();
  bool drain();  // true when something was written

  RecorderOptions options_;
  std::unique_ptr<RecordingWriter> writer_;
  std::unique_ptr<SpscRing<TelemetryRecord>> ownedRecords_;  // null: the rings are external
  std::unique_ptr<SpscRing<RuntimeEvent>> ownedEvents_;
  SpscRing<TelemetryRecord>* records_;
  SpscRing<RuntimeEvent>* events_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> stopRequested_{false};
  std::exception_ptr error_;
  bool stopped_ = false;
};

}  // namespace handover::app
