// --record FILE of the headless runner: a RunObserver that writes each run to a recording (CSV +
// JSON sidecar, app/recording) with the synchronous RecordingWriter, and the run's metadata.
#pragma once

#include <QString>
#include <memory>
#include <string>

#include "app/headless/headless_runner.hpp"
#include "app/recording/recording_format.hpp"
#include "app/recording/recording_writer.hpp"
#include "core/params/control_parameters.hpp"
#include "drivers/sim/scenario_spec.hpp"

namespace handover::app {

// What the sidecar says about a scenario run: task, object, loop period, parameters, and per
// robot its machines, fingertip friction and initial grip.
RunMetadata recordingMetadata(const drivers::sim::ScenarioSpec& scenario,
                              const core::ControlParameters& parameters,
                              const QString& scenarioFile);

// FILE for a single run; in a batch FILE with "_seed<S>" before the suffix (run.csv →
// run_seed7.csv), one recording per run.
QString recordingPathFor(const RunObserverRequest& request);

class RecordingObserver : public RunObserver {
 public:
  RecordingObserver(QString csvPath, QString scenarioFile);

  // Creates the files (throws RecordingError when they cannot be written).
  void onRunStart(const drivers::sim::ScenarioSpec& scenario,
                  const core::ControlParameters& parameters) override;
  void onEvent(const RuntimeEvent& event) noexcept override;
  void onRecord(const TelemetryRecord& record) noexcept override;
  // Writes the final sidecar; throws RecordingError with the first write error of the run.
  void onRunEnd(const RunMetrics& metrics) override;

  const QString& path() const { return csvPath_; }

 private:
  QString csvPath_;
  QString scenarioFile_;
  std::unique_ptr<RecordingWriter> writer_;
  std::string error_;  // the first write error; writing stops there
};

// The runner's built-in factory: one RecordingObserver per run at recordingPathFor(request).
RunObserverFactory recordingObserverFactory();

}  // namespace handover::app
