// The control tick allocates nothing (DESIGN.md): global operator new/delete are replaced by
// counting versions, and a window of ticks over every grip mode must not touch them.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "core/control/grip_controller.hpp"
#include "core/estimation/grasp_estimator.hpp"

namespace handover::core {
namespace {

TEST(TickAllocation, EstimationAndGripControlAllocateNothing) {
  const LimitSurfaceCurves curves(4.0);
  GraspEstimatorParameters parameters;
  parameters.fingerOffset = 0.05;
  GraspEstimator estimator(curves, parameters);
  GripController controller;
  const Eigen::Matrix3d worldFromGrasp = Eigen::Matrix3d::Identity();
  const GripMode modes[] = {GripMode::SlippingAvoidanceDynamic,
                            GripMode::SlippingAvoidanceStatic,
                            GripMode::Pivoting,
                            GripMode::ReleaseRamp,
                            GripMode::ControlledSliding,
                            GripMode::FixedForce,
                            GripMode::Hold,
                            GripMode::Open};

  const long before = handover::testing::allocationCount();
  double checksum = 0.0;
  for (int tick = 0; tick < 4000; ++tick) {
    const double t = tick * 0.002;
    Wrench f0;
    Wrench f1;
    f0.force = {0.4 * std::sin(t), 1.2 + 0.3 * std::cos(3 * t), 2.0 + std::sin(t)};
    f1.force = {-0.4 * std::sin(t), 1.2 + 0.3 * std::cos(3 * t), 2.0 + std::sin(t)};
    f0.torque = {0.0, 0.0, 3e-3 * std::sin(2 * t)};
    f1.torque = {0.0, 0.0, -3e-3 * std::sin(2 * t)};
    if (tick % 997 == 0) f0.force.z() = std::nan("");  // exercise the fault path too
    const GraspEstimate& e = estimator.step(f0, f1, worldFromGrasp, 0.002);
    const GripControlInput input{e.minGripForce, e.slipVelocity, e.freePivotForce, e.valid};
    const GripCommand command = controller.step({modes[(tick / 500) % 8], 3.0}, input, 0.002);
    checksum += command.forceReference;
  }
  const long during = handover::testing::allocationCount() - before;
  EXPECT_EQ(during, 0) << "allocations in 4000 ticks";
  EXPECT_TRUE(std::isfinite(checksum));
  // The counter does count: a vector allocates.
  const long probe = handover::testing::allocationCount();
  { std::vector<int> v(10); }
  EXPECT_GT(handover::testing::allocationCount(), probe);
}

}  // namespace
}  // namespace handover::core
