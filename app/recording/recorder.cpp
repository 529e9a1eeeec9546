// The recorder thread: drains the telemetry and event rings into the writer, pauses briefly when
// both are empty, and finishes the recording with the rings' drop counts.
#include "app/recording/recorder.hpp"

#include <chrono>

namespace handover::app {

Recorder::Recorder(const QString& csvPath, RunMetadata metadata, RecorderOptions options)
    : options_(options),
      writer_(std::make_unique<RecordingWriter>(csvPath, std::move(metadata),
                                                RecordingWriterOptions{options.flushInterval})),
      ownedRecords_(std::make_unique<SpscRing<TelemetryRecord>>(options.recordCapacity)),
      ownedEvents_(std::make_unique<SpscRing<RuntimeEvent>>(options.eventCapacity)),
      records_(ownedRecords_.get()),
      events_(ownedEvents_.get()) {}

Recorder::Recorder(const QString& csvPath, RunMetadata metadata, SpscRing<TelemetryRecord>& records,
                   SpscRing<RuntimeEvent>& events, RecorderOptions options)
    : options_(options),
      writer_(std::make_unique<RecordingWriter>(csvPath, std::move(metadata),
                                                RecordingWriterOptions{options.flushInterval})),
      records_(&records),
      events_(&events) {}

Recorder::~Recorder() {
  try {
    if (!stopped_) stop(false);
  } catch (...) {
    // A destructor must not throw; stop() reports write errors to callers that call it.
  }
}

void Recorder::start() {
  if (thread_.joinable() || stopped_) return;
  stopRequested_.store(false, std::memory_order_release);
  running_.store(true, std::memory_order_release);
  thread_ = std::thread([this] { run(); });
}

void Recorder::stop(bool endedNormally) {
  if (stopped_) return;
  stopped_ = true;
  stopRequested_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  running_.store(false, std::memory_order_release);
  if (error_) std::rethrow_exception(error_);
  // The producer has stopped pushing before stop() (one producer, stopped by the caller): what
  // is left in the rings is written here, on the control thread.
  while (drain()) {
  }
  writer_->finish(endedNormally, records_->dropped(), events_->dropped());
}

bool Recorder::drain() {
  bool wrote = false;
  RuntimeEvent event;
  while (events_->pop(event)) {
    writer_->appendEvent(event);
    wrote = true;
  }
  TelemetryRecord record;
  // Bounded batches so events stay close to their rows.
  for (int i = 0; i < 256 && records_->pop(record); ++i) {
    writer_->append(record);
    wrote = true;
  }
  return wrote;
}

void Recorder::run() {
  try {
    bool unflushed = false;
    int idleLoops = 0;
    while (!stopRequested_.load(std::memory_order_acquire)) {
      if (drain()) {
        unflushed = true;
        idleLoops = 0;
        continue;
      }
      // Idle for a while (the worker paused or stalled): make what we have readable.
      if (unflushed && ++idleLoops >= 25) {
        writer_->flush();
        unflushed = false;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(options_.idleSleepMicroseconds));
    }
    while (drain()) {
    }
  } catch (...) {
    error_ = std::current_exception();
  }
  running_.store(false, std::memory_order_release);
}

}  // namespace handover::app
