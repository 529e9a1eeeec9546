// The task controller's tick on the simulated world allocates nothing (DESIGN.md): a whole
// H2R+R2H run and an R2R run (their servo phases through robot 0's camera: the tick reads the
// vision output and publishes the camera poses), estimator, state machines, grip control and the
// plant's lockstep steps included, under the counting operator new. The lockstep vision step
// between the ticks allocates (OpenCV) and is not counted: it is not part of the tick.
#include <gtest/gtest.h>

#include <cstdio>

#include "allocation_counter.hpp"
#include "scenario_runner_support.hpp"

namespace handover::app {
namespace {

long allocationsDuringTicks(const char* file, double seconds, double shareTime = 20.0) {
  drivers::sim::ScenarioSpec spec = testing::shippedScenario(file);
  spec.duration = seconds;
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  core::ControlParameters parameters = testing::defaultParameters();
  parameters.shareTime = shareTime;
  SimHandoverTask task(spec, parameters, curves);
  long events = 0;
  task.setEventSink(
      [](void* context, const RuntimeEvent&) {
        ++*static_cast<long*>(context);
        return true;
      },
      &events);
  LockstepLoop loop(task, 1.0 / parameters.loopRate);
  long allocations = 0;
  while (!loop.finished()) {
    const long before = handover::testing::allocationCount();
    loop.tick();
    allocations += handover::testing::allocationCount() - before;
    loop.betweenTicks();  // the camera frame when one is due (outside the tick)
    loop.nextTick();
  }
  EXPECT_GE(events, 3) << file;  // the run did go through its transitions
  if (task.vision() != nullptr) {
    const FrameTiming& timing = task.vision()->timing();
    EXPECT_GT(timing.frames, 100u) << file;  // the servo ran on camera frames
    std::printf("%s: %llu camera frames, %.2f ms mean, %.2f ms max (render + pipeline)\n", file,
                static_cast<unsigned long long>(timing.frames),
                1e3 * timing.total / static_cast<double>(timing.frames), 1e3 * timing.max);
  }
  return allocations;
}

TEST(TaskAllocation, TicksOnTheSimulatedWorldAllocateNothing) {
  EXPECT_EQ(allocationsDuringTicks("h2r_r2h_object_B.json", 28.0), 0);
  // The R2R receiver cues 0.5 s after its grasp (T_share): unloading, cue, release within 9 s.
  EXPECT_EQ(allocationsDuringTicks("r2r_object_C.json", 9.0, 0.5), 0);
}

}  // namespace
}  // namespace handover::app
