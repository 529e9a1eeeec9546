// step() of every state machine allocates nothing (DESIGN.md: the tick never allocates): global
// operator new is replaced by a counting version and only the step() calls are measured, over
// scripted runs that pass through every state, transition events and fault ticks included.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "core/fsm/handover_fsm.hpp"

namespace handover::core::fsm {
namespace {

// Plays a piecewise-constant script of inputs; the arm completes each motion on the next tick.
template <typename Machine>
struct Runner {
  Machine fsm;
  FsmInputs in;
  long allocations = 0;
  int transitions = 0;
  double time = 0.0;

  Runner() {
    in.valid = true;
    in.period = 0.002;
    in.visionValid = true;
    in.contacts = 2;
    in.retreatDirection = Eigen::Vector3d(-1.0, 0.0, 0.0);
    in.regraspDirection = Eigen::Vector3d(0.0, 0.0, 1.0);
    in.presentDisplacement = Eigen::Vector3d(0.0, 0.05, 0.0);
  }
  void run(double seconds) {
    const int n = static_cast<int>(seconds / in.period);
    for (int i = 0; i < n; ++i) {
      in.time = time;
      const long before = handover::testing::allocationCount();
      const FsmOutput out = fsm.step(in);
      allocations += handover::testing::allocationCount() - before;
      if (out.arm.motionId != 0) in.completedMotionId = out.arm.motionId;
      if (out.transition) ++transitions;
      time += in.period;
    }
  }
};

TEST(FsmAllocation, StepAllocatesNothingInAnyMachine) {
  Runner<R2hFsm> r2h;
  r2h.in.verticalForce = -2.0;
  r2h.in.gripForce = 3.0;
  r2h.in.gripForceReference = 3.0;
  r2h.run(1.5);  // Init → Wait
  r2h.in.verticalForce = -0.8;
  r2h.run(0.1);  // Sharing
  r2h.in.valid = false;
  r2h.run(0.1);  // faults
  r2h.in.valid = true;
  r2h.in.verticalForce = -2.0;
  r2h.run(0.1);  // Wait
  r2h.in.verticalForce = -0.8;
  r2h.run(0.6);  // Sharing, Eq. 16 armed (T_arm)
  r2h.in.verticalForce = -0.3;
  r2h.run(0.4);  // the partner takes the weight (its taking action lasts T_on)
  r2h.in.pullForce = 1.0;
  r2h.run(0.1);  // Sharing → Release
  r2h.in.gripForce = 0.0;
  r2h.in.gripForceReference = 0.0;
  r2h.run(0.1);  // End
  EXPECT_TRUE(r2h.fsm.finished());
  EXPECT_EQ(r2h.transitions, 6);

  Runner<R2rGiverFsm> giver;
  giver.in.gripForce = 3.0;
  giver.in.gripForceReference = 3.0;
  giver.run(0.3);  // Init → Wait
  giver.in.pullForce = 1.0;
  giver.run(0.01);  // Release
  giver.in.pullForce = 0.0;
  giver.in.virtualSlipVelocity = 1.0;
  giver.run(0.7);  // cue over, ramp, Eq. 18 → Wait, abort cue done → Ready (SA)
  giver.in.virtualSlipVelocity = 0.0;
  giver.in.pullForce = 1.0;
  giver.run(0.01);  // Release
  giver.in.pullForce = 0.0;
  giver.run(0.2);  // the cue is over: ramp
  giver.in.gripForce = 0.0;
  giver.run(0.05);  // End (the grip under the contact threshold for contactConfirmTime)
  EXPECT_TRUE(giver.fsm.finished());

  Runner<H2rFsm> h2r;
  h2r.in.servoTrajectoryEnded = true;
  h2r.in.servoErrorNorm = 0.001;
  h2r.in.gripForce = 1.0;
  h2r.run(0.3);
  EXPECT_TRUE(h2r.fsm.finished());

  Runner<R2rReceiverFsm> receiver;
  receiver.in.servoTrajectoryEnded = true;
  receiver.in.servoErrorNorm = 0.001;
  receiver.in.gripForce = 1.0;
  receiver.run(21.0);  // Init (unloading, T_share = 20 s, cue) → Wait
  receiver.in.pullForce = -1.0;
  receiver.run(0.01);  // Regrasp
  receiver.in.pullForce = 0.0;
  receiver.run(21.0);  // Init → Wait
  receiver.in.slipVelocity = 0.2;
  receiver.run(0.01);  // End
  EXPECT_TRUE(receiver.fsm.finished());

  EXPECT_EQ(r2h.allocations + giver.allocations + h2r.allocations + receiver.allocations, 0);
  // The counter does count.
  const long probe = handover::testing::allocationCount();
  { std::vector<int> v(10); }
  EXPECT_GT(handover::testing::allocationCount(), probe);
}

}  // namespace
}  // namespace handover::core::fsm
