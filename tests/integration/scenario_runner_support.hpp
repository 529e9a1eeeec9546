// Shared by the end-to-end tests: run a shipped scenario in lockstep (LockstepLoop) through the
// task and collect its records' summary and its events.
#pragma once

#include <QDir>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/config/object_database.hpp"
#include "app/config/parameter_schema.hpp"
#include "app/config/scenario_file.hpp"
#include "app/runtime/lockstep_loop.hpp"
#include "app/task/sim_handover_task.hpp"
#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR, HANDOVER_TARGET_DIR

namespace handover::app::testing {

struct ScenarioRun {
  std::vector<RuntimeEvent> events;
  std::vector<TelemetryRecord> records;  // decimated: every `keepEvery`-th tick
  bool dropped = false;
  double endTime = 0.0;
  std::vector<std::string> forceNoiseMessages;  // SimHandoverTask::forceNoiseMessage per robot
  std::vector<std::string> unsettledMessages;   // SimHandoverTask::unsettledInitMessage per robot
};

inline drivers::sim::ScenarioSpec shippedScenario(const std::string& name) {
  const QDir resources(QString::fromUtf8(HANDOVER_RESOURCE_DIR));
  const auto objects = ObjectDatabase::load(resources.filePath(QStringLiteral("objects.json")));
  return loadScenario(
      resources.filePath(QStringLiteral("scenarios/") + QString::fromStdString(name)), objects);
}

// R2H of a shipped H2R → R2H scenario (object A's by default) from the robot already holding
// the object with `initialGrip` (no camera phase), `duration` seconds: the short live run of the
// window's tests and benchmarks.
inline drivers::sim::ScenarioSpec r2hFromHoldingScenario(
    double duration, const std::string& scenario = "h2r_r2h_object_A.json",
    double initialGrip = 6.0) {
  drivers::sim::ScenarioSpec spec = shippedScenario(scenario);
  spec.task = drivers::sim::TaskKind::R2H;
  spec.giver.enabled = false;
  spec.robots[0].startsHolding = true;
  spec.robots[0].initialGrip = initialGrip;
  spec.robots[0].startOffset.setZero();
  spec.duration = duration;
  return spec;
}

inline core::ControlParameters defaultParameters() {
  const QDir resources(QString::fromUtf8(HANDOVER_RESOURCE_DIR));
  return ParameterSchema::load(resources.filePath(QStringLiteral("parameters.json"))).defaults();
}

inline ScenarioRun runScenario(const drivers::sim::ScenarioSpec& spec,
                               const core::ControlParameters& parameters, int keepEvery = 10) {
  // Shared by the runs with the default k; other parameters get their own (SimHandoverTask).
  static const auto curves =
      std::make_shared<const core::LimitSurfaceCurves>(defaultParameters().pressureExponent);
  ScenarioRun run;
  SimHandoverTask task(spec, parameters, curves);
  task.setEventSink(
      [](void* context, const RuntimeEvent& event) {
        static_cast<ScenarioRun*>(context)->events.push_back(event);
        return true;
      },
      &run);
  LockstepLoop loop(task, 1.0 / parameters.loopRate);
  loop.run([&](const TelemetryRecord& record) {
    if (record.tick % static_cast<std::uint64_t>(keepEvery) == 0) run.records.push_back(record);
    return true;
  });
  run.dropped = task.world().truth().dropped;
  run.endTime = task.time();
  for (int r = 0; r < static_cast<int>(spec.robots.size()); ++r) {
    run.forceNoiseMessages.push_back(task.forceNoiseMessage(r));
    run.unsettledMessages.push_back(task.unsettledInitMessage(r));
  }
  return run;
}

}  // namespace handover::app::testing
