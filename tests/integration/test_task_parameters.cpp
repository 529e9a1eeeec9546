// The parameters a run is given are the ones its controller uses: the limit-surface table of the
// robots' estimators follows contact.pressure_exponent (SPEC §1, k), whatever table the caller
// shares (the headless runner, studies and the window share one between runs).
#include <gtest/gtest.h>

#include <memory>

#include "scenario_runner_support.hpp"

namespace handover::app {
namespace {

TEST(TaskParameters, TheEstimatorsUseTheLimitSurfaceOfTheRunsPressureExponent) {
  const drivers::sim::ScenarioSpec spec = testing::r2hFromHoldingScenario(1.0);
  const auto shared = std::make_shared<const core::LimitSurfaceCurves>(4.0);

  core::ControlParameters hertz = testing::defaultParameters();
  hertz.pressureExponent = 2.0;
  const SimHandoverTask hertzTask(spec, hertz, shared);
  EXPECT_EQ(hertzTask.estimator(0).curves().constants().exponent, 2.0);
  EXPECT_NEAR(hertzTask.estimator(0).curves().xi(), 0.5890, 1e-4);  // ξ at k = 2 (SPEC §1)
  EXPECT_NE(&hertzTask.estimator(0).curves(), shared.get());

  core::ControlParameters defaults = testing::defaultParameters();
  ASSERT_EQ(defaults.pressureExponent, 4.0);
  const SimHandoverTask defaultTask(spec, defaults, shared);
  EXPECT_EQ(&defaultTask.estimator(0).curves(), shared.get());  // the shared table, not a copy
  EXPECT_NEAR(defaultTask.estimator(0).curves().xi(), 0.6354, 1e-4);  // ξ at k = 4
}

}  // namespace
}  // namespace handover::app
