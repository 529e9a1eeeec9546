// One full control tick of the grip-control core: two contacts' limit surfaces with μ and κ·μ
// (four LS solves), both observer steps and the SA dynamic step. Report the median.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/control/grip_controller.hpp"
#include "core/estimation/grasp_estimator.hpp"

namespace {

using namespace handover::core;

void fingerLoads(int tick, Wrench& f0, Wrench& f1) {
  const double t = tick * 0.002;
  f0.force = {0.3 * std::sin(t), 1.4 + 0.2 * std::cos(3 * t), 2.5 + 0.5 * std::sin(t)};
  f1.force = {-0.3 * std::sin(t), 1.4 + 0.2 * std::cos(3 * t), 2.5 + 0.5 * std::sin(t)};
  f0.torque = {0.0, 0.0, 2e-3 * std::sin(2 * t)};
  f1.torque = {0.0, 0.0, -2e-3 * std::sin(2 * t)};
}

void BM_ControlTick(benchmark::State& state) {
  const LimitSurfaceCurves curves(4.0);
  GraspEstimatorParameters parameters;
  parameters.fingerOffset = 0.05;
  GraspEstimator estimator(curves, parameters);
  GripController controller;
  const Eigen::Matrix3d worldFromGrasp = Eigen::Matrix3d::Identity();
  Wrench loads[2][256];
  for (int i = 0; i < 256; ++i) fingerLoads(i * 7, loads[0][i], loads[1][i]);
  int tick = 0;
  for (auto _ : state) {
    const int i = tick++ & 255;
    const GraspEstimate& e = estimator.step(loads[0][i], loads[1][i], worldFromGrasp, 0.002);
    const GripCommand command =
        controller.step({GripMode::SlippingAvoidanceDynamic, 0.0},
                        {e.minGripForce, e.slipVelocity, e.freePivotForce, e.valid}, 0.002);
    benchmark::DoNotOptimize(command.forceReference);
  }
}
BENCHMARK(BM_ControlTick)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_ContactLimitSurface(benchmark::State& state) {
  const LimitSurfaceCurves curves(4.0);
  const ContactFriction friction;
  double torsion = 1e-4;
  for (auto _ : state) {
    torsion = torsion * 1.0001 + 1e-7;
    if (torsion > 5e-3) torsion = 1e-4;
    benchmark::DoNotOptimize(evaluateContact(curves, friction, {2.5, 1.3, torsion}, 0.0));
  }
}
BENCHMARK(BM_ContactLimitSurface);

void BM_LimitSurfaceTable(benchmark::State& state) {
  for (auto _ : state) {
    const LimitSurfaceCurves curves(4.0);
    benchmark::DoNotOptimize(curves.xi());
  }
}
BENCHMARK(BM_LimitSurfaceTable)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
