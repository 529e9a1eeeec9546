// The task controller's tick on the simulated world allocates nothing (DESIGN.md): a whole
// H2R+R2H run and an R2R run, estimator, state machines, grip control and the plant's lockstep
// steps included, under the counting operator new.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "scenario_runner_support.hpp"

namespace handover::app {
namespace {

long allocationsDuringTicks(const char* file, double seconds) {
  drivers::sim::ScenarioSpec spec = testing::shippedScenario(file);
  spec.duration = seconds;
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  SimHandoverTask task(spec, testing::defaultParameters(), curves);
  long events = 0;
  task.setEventSink(
      [](void* context, const RuntimeEvent&) {
        ++*static_cast<long*>(context);
        return true;
      },
      &events);
  TickContext context;
  TelemetryRecord record;
  const long before = handover::testing::allocationCount();
  while (!task.finished()) {
    task.tick(context, record);
    ++context.tick;
  }
  const long allocations = handover::testing::allocationCount() - before;
  EXPECT_GE(events, 3) << file;  // the run did go through its transitions
  return allocations;
}

TEST(TaskAllocation, TicksOnTheSimulatedWorldAllocateNothing) {
  EXPECT_EQ(allocationsDuringTicks("h2r_r2h_object_B.json", 24.0), 0);
  EXPECT_EQ(allocationsDuringTicks("r2r_object_C.json", 8.0), 0);
}

}  // namespace
}  // namespace handover::app
