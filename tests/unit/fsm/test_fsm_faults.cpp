// Safe behaviour on faults (docs/method.md §5, DESIGN "faults are values"): in every state of every
// machine, a stale/invalid or non-finite tick — with inputs that would otherwise fire that state's
// guards — fires nothing, keeps the grip (Hold) and stops the arm; "object lost" in the servo
// phases stops the arm without closing; and a randomized run checks the same invariants plus that
// every fired guard really held on that tick's inputs.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>

#include "fsm_test_support.hpp"

namespace handover::core::fsm {
namespace {

using testing::Driver;
using testing::kInf;
using testing::kNaN;

enum class Fault {
  Invalid,
  NanVerticalForce,
  NanPullForce,
  InfPullForce,
  NanGripForce,
  NanGripReference,
  NanSlipVelocity,
  InfSlipVelocity,
  NanTime,
  ZeroPeriod,
  NanPeriod,
};
constexpr Fault kFaults[] = {
    Fault::Invalid,      Fault::NanVerticalForce, Fault::NanPullForce,    Fault::InfPullForce,
    Fault::NanGripForce, Fault::NanGripReference, Fault::NanSlipVelocity, Fault::InfSlipVelocity,
    Fault::NanTime,      Fault::ZeroPeriod,       Fault::NanPeriod};

const char* faultName(Fault f) {
  switch (f) {
    case Fault::Invalid:
      return "invalid";
    case Fault::NanVerticalForce:
      return "nan f_z^w";
    case Fault::NanPullForce:
      return "nan f_pull";
    case Fault::InfPullForce:
      return "inf f_pull";
    case Fault::NanGripForce:
      return "nan f_n";
    case Fault::NanGripReference:
      return "nan f_n,ref";
    case Fault::NanSlipVelocity:
      return "nan omega";
    case Fault::InfSlipVelocity:
      return "inf omega";
    case Fault::NanTime:
      return "nan time";
    case Fault::ZeroPeriod:
      return "zero period";
    case Fault::NanPeriod:
      return "nan period";
  }
  return "?";
}

void applyFault(FsmInputs& in, Fault f) {
  switch (f) {
    case Fault::Invalid:
      in.valid = false;
      break;
    case Fault::NanVerticalForce:
      in.verticalForce = kNaN;
      break;
    case Fault::NanPullForce:
      in.pullForce = kNaN;
      break;
    case Fault::InfPullForce:
      in.pullForce = kInf;
      break;
    case Fault::NanGripForce:
      in.gripForce = kNaN;
      break;
    case Fault::NanGripReference:
      in.gripForceReference = kNaN;
      break;
    case Fault::NanSlipVelocity:
      in.slipVelocity = kNaN;
      break;
    case Fault::InfSlipVelocity:
      in.slipVelocity = -kInf;
      break;
    case Fault::NanTime:
      in.time = kNaN;
      break;
    case Fault::ZeroPeriod:
      in.period = 0.0;
      break;
    case Fault::NanPeriod:
      in.period = kNaN;
      break;
  }
}

// Steps the machine on faulted copies of d.in for `ticks` ticks and checks the safe directive.
template <typename Machine, typename State>
void expectSafeHold(Machine& fsm, Driver<Machine>& d, Fault fault, State state, int ticks,
                    const std::string& where) {
  SCOPED_TRACE(where + " / " + faultName(fault));
  for (int i = 0; i < ticks; ++i) {
    FsmInputs in = d.in;
    in.time = d.now() + i * testing::kPeriod;
    in.completedMotionId = d.arm.completed();
    applyFault(in, fault);
    const FsmOutput out = fsm.step(in);
    ASSERT_FALSE(out.transition) << out.transition->guard;
    ASSERT_TRUE(out.faultHold);
    ASSERT_EQ(out.grip.mode, GripMode::Hold);
    ASSERT_EQ(out.arm.kind, ArmMotionKind::Stop);
    ASSERT_FALSE(out.servoEnabled);
    ASSERT_EQ(fsm.state(), state);
  }
}

TEST(FsmFaults, R2hNeverReleasesOrOpensOnAFaultInAnyState) {
  for (const R2hState state :
       {R2hState::Init, R2hState::Wait, R2hState::Sharing, R2hState::Release, R2hState::End}) {
    for (const Fault fault : kFaults) {
      R2hFsm fsm;
      Driver<R2hFsm> d(fsm);
      ASSERT_TRUE(testing::driveR2h(d, fsm, state)) << stateName(state);
      // Values that fire Eq. 14 and both parts of Eq. 16, with the grip at 0 ("grip released").
      d.in.verticalForce = 2.0;
      d.in.pullForce = 5.0;
      d.in.gripForce = 0.0;
      d.in.gripForceReference = 0.0;
      expectSafeHold(fsm, d, fault, state, 30, stateName(state));
    }
  }
}

TEST(FsmFaults, R2hSharingReleasesOnlyOnceTheSampleIsGoodAgain) {
  R2hFsm fsm;
  Driver<R2hFsm> d(fsm);
  ASSERT_TRUE(testing::driveR2h(d, fsm, R2hState::Sharing));
  d.tickFor(0.5);             // T_arm: Eq. 16 is armed
  d.in.verticalForce = -0.3;  // the partner takes the weight for T_on (its taking action)
  d.tickFor(0.4);
  d.in.pullForce = 5.0;
  d.in.verticalForce = kNaN;  // the pull alone would fire Eq. 16: a NaN sample must not
  d.tickFor(0.2);
  EXPECT_EQ(fsm.state(), R2hState::Sharing);
  EXPECT_EQ(d.last.grip.mode, GripMode::Hold);
  d.in.verticalForce = -0.8;
  d.in.valid = false;  // stale
  d.tickFor(0.2);
  EXPECT_EQ(fsm.state(), R2hState::Sharing);
  d.in.valid = true;
  d.tick();
  EXPECT_EQ(fsm.state(), R2hState::Release);
}

TEST(FsmFaults, R2rGiverNeverReleasesOnAFaultInAnyState) {
  for (const R2rGiverState state :
       {R2rGiverState::Init, R2rGiverState::Wait, R2rGiverState::Release, R2rGiverState::End}) {
    for (const Fault fault : kFaults) {
      R2rGiverFsm fsm;
      Driver<R2rGiverFsm> d(fsm);
      ASSERT_TRUE(testing::driveGiver(d, fsm, state)) << stateName(state);
      d.idealGripper = false;
      d.in.pullForce = 5.0;             // Eq. 17
      d.in.virtualSlipVelocity = 50.0;  // Eq. 18
      d.in.gripForce = 0.0;             // grip released
      d.in.gripForceReference = 0.0;
      const double angle = fsm.virtualAngle();
      expectSafeHold(fsm, d, fault, state, 30, stateName(state));
      EXPECT_DOUBLE_EQ(fsm.virtualAngle(), angle);  // ϑ_g not integrated on faults
    }
    // A NaN ω_g is a fault for the giver.
    R2rGiverFsm fsm;
    Driver<R2rGiverFsm> d(fsm);
    ASSERT_TRUE(testing::driveGiver(d, fsm, state));
    d.in.pullForce = 5.0;
    d.in.virtualSlipVelocity = kNaN;
    for (int i = 0; i < 20; ++i) {
      const FsmOutput out = d.tick();
      ASSERT_FALSE(out.transition);
      ASSERT_EQ(out.grip.mode, GripMode::Hold);
    }
  }
}

TEST(FsmFaults, H2rHoldsOnAFaultInAnyState) {
  for (const H2rState state :
       {H2rState::Init, H2rState::Grasp, H2rState::MoveBack, H2rState::Holding}) {
    for (const Fault fault : kFaults) {
      H2rFsm fsm;
      Driver<H2rFsm> d(fsm);
      ASSERT_TRUE(testing::driveH2r(d, fsm, state)) << stateName(state);
      d.in.servoTrajectoryEnded = true;
      d.in.servoErrorNorm = 0.0;
      d.in.contacts = 2;
      d.in.gripForce = 2.0;
      d.in.slipVelocity = 0.0;
      expectSafeHold(fsm, d, fault, state, 30, stateName(state));
    }
  }
}

TEST(FsmFaults, R2rReceiverHoldsOnAFaultInAnyState) {
  for (const R2rReceiverState state : {R2rReceiverState::Init, R2rReceiverState::Wait,
                                       R2rReceiverState::Regrasp, R2rReceiverState::End}) {
    for (const Fault fault : kFaults) {
      R2rReceiverFsm fsm;
      Driver<R2rReceiverFsm> d(fsm);
      ASSERT_TRUE(testing::driveReceiver(d, fsm, state)) << stateName(state);
      d.in.servoTrajectoryEnded = true;
      d.in.servoErrorNorm = 0.0;
      d.in.contacts = 2;
      d.in.gripForce = 2.0;
      d.in.pullForce = -5.0;  // Eq. 19
      expectSafeHold(fsm, d, fault, state, 30, stateName(state));
    }
  }
}

TEST(FsmFaults, H2rObjectLostStopsTheArmAndNeverClosesFurther) {
  H2rFsm fsm;
  Driver<H2rFsm> d(fsm);
  ASSERT_TRUE(testing::driveH2r(d, fsm, H2rState::Init));
  d.in.visionValid = false;
  d.in.servoTrajectoryEnded = true;
  d.in.servoErrorNorm = 0.0;
  for (int i = 0; i < 50; ++i) {
    const FsmOutput out = d.tick();
    ASSERT_FALSE(out.transition);
    ASSERT_EQ(out.grip.mode, GripMode::Hold);  // the open gripper stays as it is
    ASSERT_EQ(out.arm.kind, ArmMotionKind::Stop);
    ASSERT_FALSE(out.servoEnabled);
    ASSERT_TRUE(out.faultHold);
  }
  d.in.visionValid = true;
  d.in.servoErrorNorm = kNaN;  // a NaN error is as good as lost
  d.tickFor(0.1);
  EXPECT_EQ(fsm.state(), H2rState::Init);
  d.in.servoErrorNorm = 0.001;
  d.tick();
  ASSERT_EQ(fsm.state(), H2rState::Grasp);

  // Lost while closing: the reference freezes at the force already measured (≤ the closing force),
  // and contact does not start SA while the object is lost.
  d.in.visionValid = false;
  d.in.contacts = 1;
  d.in.gripForce = 0.2;
  FsmOutput out = d.tick();
  EXPECT_EQ(out.grip.mode, GripMode::FixedForce);
  EXPECT_DOUBLE_EQ(out.grip.fixedForce, 0.2);
  EXPECT_EQ(out.arm.kind, ArmMotionKind::Stop);
  EXPECT_FALSE(out.servoEnabled);
  d.in.contacts = 2;
  d.in.gripForce = 3.0;  // measured above the closing force: never command more than 0.5 N
  out = d.tick();
  EXPECT_DOUBLE_EQ(out.grip.fixedForce, 0.5);
  EXPECT_EQ(fsm.state(), H2rState::Grasp);
  d.in.visionValid = true;
  d.tickFor(0.04);  // the contact must hold for contactConfirmTime
  EXPECT_EQ(fsm.state(), H2rState::MoveBack);

  // After the grasp the camera no longer matters.
  d.in.visionValid = false;
  out = d.tick();
  EXPECT_FALSE(out.faultHold);
  EXPECT_EQ(out.grip.mode, GripMode::SlippingAvoidanceDynamic);
}

TEST(FsmFaults, R2rReceiverObjectLostWhileServoingOrClosing) {
  R2rReceiverFsm fsm;
  Driver<R2rReceiverFsm> d(fsm);
  ASSERT_TRUE(testing::driveReceiver(d, fsm, R2rReceiverState::Init));
  d.in.visionValid = false;
  d.in.servoTrajectoryEnded = true;
  d.in.servoErrorNorm = 0.0;
  d.tickFor(0.1);
  EXPECT_EQ(fsm.initPhase(), R2rReceiverInitPhase::Servoing);
  EXPECT_EQ(d.last.grip.mode, GripMode::Hold);
  EXPECT_EQ(d.last.arm.kind, ArmMotionKind::Stop);
  d.in.visionValid = true;
  d.tick();
  ASSERT_EQ(fsm.initPhase(), R2rReceiverInitPhase::Closing);
  d.in.visionValid = false;
  d.in.contacts = 2;
  d.in.gripForce = 0.3;
  d.tickFor(0.1);
  EXPECT_EQ(fsm.initPhase(), R2rReceiverInitPhase::Closing);
  EXPECT_EQ(d.last.grip.mode, GripMode::FixedForce);
  EXPECT_DOUBLE_EQ(d.last.grip.fixedForce, 0.3);
}

TEST(FsmFaults, MoveBackInterruptedByAFaultIsIssuedAgain) {
  H2rFsm fsm;
  Driver<H2rFsm> d(fsm);
  ASSERT_TRUE(testing::driveH2r(d, fsm, H2rState::MoveBack));
  const std::uint32_t first = fsm.moveBackMotionId();
  d.tickFor(0.05);  // halfway through the 0.1 s move
  d.in.valid = false;
  d.tick();
  EXPECT_EQ(d.arm.cancelled(), 1);
  d.in.valid = true;
  d.tick();
  EXPECT_NE(fsm.moveBackMotionId(), first);
  EXPECT_EQ(d.arm.started(), 2);
  d.in.slipVelocity = 0.0;
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == H2rState::Holding; }, 200));
}

// Random inputs with random faults: on every fault tick the safe directive and no transition; on
// every transition, its guard holds on that tick's inputs.
class RandomInputs {
 public:
  explicit RandomInputs(unsigned seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }
  // Each signal keeps its value for a while (changes with 2 % per tick), so that the settle
  // timers and the relative motions can complete and the machines move through their states.
  void fill(FsmInputs& in) {
    in.valid = true;
    in.period = testing::kPeriod;
    if (chance(kChange)) in.verticalForce = uniform(-3.0, 1.5);
    if (chance(kChange)) in.pullForce = uniform(-1.5, 1.5);
    if (chance(kChange)) in.pullDefined = !chance(0.1);
    if (chance(kChange)) in.gripForce = chance(0.2) ? 0.0 : uniform(0.0, 4.0);
    if (chance(kChange)) in.gripForceReference = chance(0.2) ? 0.0 : uniform(0.0, 4.0);
    if (chance(kChange)) in.contacts = chance(0.7) ? 2 : static_cast<int>(uniform(0.0, 1.99));
    if (chance(kChange)) in.slipVelocity = chance(0.6) ? 0.0 : uniform(-0.3, 0.3);
    if (chance(kChange)) in.virtualSlipVelocity = uniform(-0.5, 0.5);
    if (chance(kChange)) in.visionValid = !chance(0.2);
    if (chance(kChange)) in.servoTrajectoryEnded = chance(0.5);
    if (chance(kChange)) in.servoErrorNorm = uniform(0.0, 0.004);
    in.retreatDirection = Eigen::Vector3d(-1.0, 0.0, 0.0);
    in.regraspDirection = Eigen::Vector3d(0.0, 0.0, 1.0);
    in.presentDisplacement = Eigen::Vector3d(0.0, 0.05, 0.0);
  }
  Fault fault() {
    return kFaults[static_cast<std::size_t>(uniform(0.0, std::size(kFaults) - 0.01))];
  }

 private:
  static constexpr double kChange = 0.02;
  std::mt19937 rng_;
};

// Re-evaluates the guard an event names on the inputs of its tick. The R2R cue guards (Eqs. 17,
// 19, 20) compare f_pull measured from the machine's baseline: the value the event logs, which
// must be finite and within the range of loads the inputs can make.
bool guardHeld(const TransitionEvent& e, const FsmInputs& in, const ControlParameters& p,
               double fzInitial, double virtualAngle) {
  const std::string guard = e.guard;
  const double pull = in.pullDefined ? in.pullForce : 0.0;
  if (guard == "Eq. 14") return loadSharingStarted(in.verticalForce, fzInitial, p.shareRatio);
  if (guard == "Eq. 15") return loadSharingWithdrawn(in.verticalForce, fzInitial, p.withdrawRatio);
  if (guard == "Eq. 16")
    return releaseCueDetected(in.verticalForce, pull, p.liftThreshold, p.pullThreshold);
  const double giverCue = e.value("f_pull,g");
  const double receiverCue = e.value("f_pull,r");
  if (guard == "Eq. 17") return giverPullCueDetected(giverCue, p.pullThreshold);
  if (guard == "Eq. 18") return virtualSlipExceeded(virtualAngle, p.virtualAngleThreshold);
  if (guard == "Eq. 19") return receiverAbortCueDetected(receiverCue, p.pullThreshold);
  if (guard == "Eq. 20")
    return fullLoadArrived(receiverCue, in.slipVelocity, p.pullThreshold, p.slipVelocityThreshold);
  if (guard == "grasp reached")
    return graspPoseReached(in.servoTrajectoryEnded, in.servoErrorNorm, p.servoTolerance);
  if (guard == "contact at min grip force")
    return graspContactEstablished(in.contacts, in.gripForce, p.closingGripForce);
  if (guard == "grip released")
    return gripReleased(in.gripForce, in.gripForceReference, p.contactThreshold);
  return true;  // the named timing conditions ("presented", "cue sent", …)
}

template <typename Machine, typename Extra>
void randomRun(unsigned seed, const Extra& extra, std::set<std::string>& guardsSeen,
               int& faultTicks) {
  SCOPED_TRACE(seed);
  ControlParameters fast;  // short motions, so that fault bursts rarely cut all of them
  fast.presentDuration = 0.1;
  fast.cueDuration = 0.05;
  fast.moveBackDuration = 0.1;
  fast.regraspDuration = 0.1;
  fast.shareTime = 0.2;  // the R2R receiver cues within a run of 10 s
  fast.unloadTime = 0.2;
  Machine fsm(fast);
  testing::IdealArm arm;
  RandomInputs random(seed);
  FsmInputs in;
  bool inFaultBurst = false;
  for (int tick = 0; tick < 5000; ++tick) {
    random.fill(in);
    in.time = tick * testing::kPeriod;
    in.completedMotionId = arm.completed();
    FsmInputs sample = in;
    // Faults come in bursts (a few ticks every ~0.5 s), each tick with a random kind.
    inFaultBurst = inFaultBurst ? !random.chance(0.15) : random.chance(0.004);
    bool faulted = inFaultBurst;
    const Fault fault = random.fault();
    if (faulted) applyFault(sample, fault);
    // Without a pull direction f_pull is not read: a NaN there is no fault.
    if ((fault == Fault::NanPullForce || fault == Fault::InfPullForce) && !sample.pullDefined) {
      faulted = false;
    }
    const auto stateBefore = fsm.state();
    const double fzInitialBefore = extra.fzInitial(fsm);
    const FsmOutput out = fsm.step(sample);
    arm.apply(out.arm, testing::kPeriod);
    if (faulted) {
      ++faultTicks;
      ASSERT_TRUE(out.faultHold) << faultName(fault) << " at tick " << tick;
      ASSERT_EQ(out.grip.mode, GripMode::Hold);
      ASSERT_EQ(out.arm.kind, ArmMotionKind::Stop);
      ASSERT_FALSE(out.transition);
      ASSERT_EQ(fsm.state(), stateBefore);
    }
    if (out.grip.mode == GripMode::Open || out.grip.mode == GripMode::ReleaseRamp) {
      ASSERT_FALSE(faulted);
    }
    if (out.transition) {
      guardsSeen.insert(out.transition->guard);
      ASSERT_TRUE(guardHeld(*out.transition, sample, fsm.parameters(), fzInitialBefore,
                            extra.virtualAngle(fsm)))
          << out.transition->guard << " at tick " << tick;
    }
    if (fsm.finished() && random.chance(0.01)) fsm.reset();
  }
}

struct NoExtra {
  template <typename M>
  double fzInitial(const M&) const {
    return kNaN;
  }
  template <typename M>
  double virtualAngle(const M&) const {
    return kNaN;
  }
};

struct R2hExtra : NoExtra {
  double fzInitial(const R2hFsm& m) const { return m.initialVerticalForce(); }
};

struct GiverExtra : NoExtra {
  double virtualAngle(const R2rGiverFsm& m) const { return m.virtualAngle(); }
};

TEST(FsmFaults, RandomizedInputsKeepTheSafetyInvariants) {
  std::set<std::string> r2h, giver, h2r, receiver;
  int faultTicks = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    randomRun<R2hFsm>(seed, R2hExtra{}, r2h, faultTicks);
    randomRun<R2rGiverFsm>(seed, GiverExtra{}, giver, faultTicks);
    randomRun<H2rFsm>(seed, NoExtra{}, h2r, faultTicks);
    randomRun<R2rReceiverFsm>(seed, NoExtra{}, receiver, faultTicks);
  }
  EXPECT_GT(faultTicks, 2000);  // of 160 000 ticks
  // The random walk reached every guard (so the invariants were checked around all of them).
  using Set = std::set<std::string>;
  EXPECT_EQ(r2h, (Set{"weight acquired", "Eq. 14", "Eq. 15", "Eq. 16", "grip released"}));
  EXPECT_EQ(giver, (Set{"presented", "Eq. 17", "Eq. 18", "grip released"}));
  EXPECT_EQ(h2r,
            (Set{"grasp reached", "contact at min grip force", "move back done, load stable"}));
  EXPECT_EQ(receiver, (Set{"cue sent", "Eq. 19", "Eq. 20", "regrasp done"}));
}

}  // namespace
}  // namespace handover::core::fsm
