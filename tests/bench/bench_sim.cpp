// Throughput of the simulated world alone (no controller): the H2R scenario with object A and
// the R2R scenario with object C at 500 Hz ticks, 1 ms plant steps included. Reports simulated
// seconds per wall second as the counter "realtime_factor". Target: ≥ 50× on one core.
// HANDOVER_BENCH_SIM_ITERATIONS (default 3) sets the runs per benchmark (the ctest smoke run: 1).
#include <benchmark/benchmark.h>

#include <QDir>
#include <cstdlib>

#include "app/config/object_database.hpp"
#include "app/config/scenario_file.hpp"
#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR, HANDOVER_TARGET_DIR
#include "drivers/sim/sim_world.hpp"

namespace {

using namespace handover;

drivers::sim::ScenarioSpec scenario(const char* file) {
  const QDir resources(QString::fromUtf8(HANDOVER_RESOURCE_DIR));
  const auto objects =
      app::ObjectDatabase::load(resources.filePath(QStringLiteral("objects.json")));
  return app::loadScenario(resources.filePath(QStringLiteral("scenarios/") + QLatin1String(file)),
                           objects);
}

std::int64_t iterations() {
  const char* text = std::getenv("HANDOVER_BENCH_SIM_ITERATIONS");
  const long value = text != nullptr ? std::atol(text) : 0;
  return value > 0 ? value : 3;
}

// Ten simulated seconds: the robot, placed at its grasp (as after the servo phase), closes on the
// object at 1 s and holds it with 6 N, so the contacts are computed for 9 of the 10 s.
void runTenSeconds(benchmark::State& state, const char* file) {
  drivers::sim::ScenarioSpec spec = scenario(file);
  spec.robots[0].startOffset.setZero();
  double simulated = 0.0;
  for (auto _ : state) {
    drivers::sim::SimWorld world(spec);
    drivers::GripperCommand grip;
    grip.kind = drivers::GripperCommand::Kind::Force;
    grip.forceReference = 6.0;
    for (int tick = 0; tick < 5000; ++tick) {
      if (tick == 500) world.gripper(0).command(grip);
      world.step(0.002);
    }
    simulated += world.time();
    benchmark::DoNotOptimize(world.truth().objectPose.position.x());
  }
  state.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

void BM_H2RObjectA(benchmark::State& state) {
  runTenSeconds(state, "h2r_r2h_object_A.json");
}
BENCHMARK(BM_H2RObjectA)->Unit(benchmark::kMillisecond)->Iterations(iterations());

void BM_R2RObjectC(benchmark::State& state) {
  runTenSeconds(state, "r2r_object_C.json");
}
BENCHMARK(BM_R2RObjectC)->Unit(benchmark::kMillisecond)->Iterations(iterations());

}  // namespace

BENCHMARK_MAIN();
