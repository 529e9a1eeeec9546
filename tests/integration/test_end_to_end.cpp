// End to end on the simulated world: every shipped scenario through the task controller (grasp
// estimator, state machines, grip controller, arm motions) against the physical plant and the
// partner models, asserting the qualitative facts of docs/method.md §7 with tolerances stated here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "app/headless/headless_runner.hpp"
#include "scenario_runner_support.hpp"

namespace handover::app {
namespace {

namespace sim = drivers::sim;
using testing::ScenarioRun;

std::vector<std::string> transitionsOf(const ScenarioRun& run, int robot) {
  std::vector<std::string> list;
  for (const RuntimeEvent& e : run.events) {
    if (e.kind == RuntimeEvent::Kind::Transition && e.robot == robot) {
      list.push_back(std::string(e.transition.machine) + ":" + e.transition.from + ">" +
                     e.transition.to);
    }
  }
  return list;
}

double transitionTime(const ScenarioRun& run, const char* machine, const char* to, int nth = 0) {
  for (const RuntimeEvent& e : run.events) {
    if (e.kind == RuntimeEvent::Kind::Transition && std::string(e.transition.machine) == machine &&
        std::string(e.transition.to) == to && nth-- == 0) {
      return e.time;
    }
  }
  return NAN;
}

template <typename Predicate>
double firstTime(const ScenarioRun& run, double after, Predicate predicate) {
  for (const TelemetryRecord& r : run.records) {
    if (r.time >= after && predicate(r)) return r.time;
  }
  return NAN;
}

double meanOver(const ScenarioRun& run, double from, double to,
                double (*signal)(const TelemetryRecord&)) {
  double sum = 0.0;
  int n = 0;
  for (const TelemetryRecord& r : run.records) {
    if (r.time >= from && r.time < to) {
      sum += signal(r);
      ++n;
    }
  }
  return n > 0 ? sum / n : NAN;
}

struct HandoverFacts {
  double cue = NAN;               // H2R MoveBack entered
  double giverReleased = NAN;     // the human giver's hand is off the object
  double holdingGrip = NAN;       // robot's grip in Holding (N)
  double holdingShear = NAN;      // its tangential load (N)
  double pullStart = NAN;         // the R2H receiver starts pulling
  double robotReleased = NAN;     // the robot's true grip below the contact threshold
  double supportAtRelease = NAN;  // the receiver's upward force then, per weight
};

HandoverFacts factsOf(const ScenarioRun& run) {
  HandoverFacts f;
  f.cue = transitionTime(run, "H2R", "MoveBack");
  f.giverReleased = firstTime(run, f.cue, [](const TelemetryRecord& r) {
    return r.giverPhase == static_cast<std::uint8_t>(sim::HumanGiver::Phase::Gone);
  });
  const double r2hStart = transitionTime(run, "R2H", "Wait");
  f.holdingGrip = meanOver(run, r2hStart - 2.5, r2hStart - 0.5,
                           [](const TelemetryRecord& r) { return r.robots[0].gripForce; });
  f.holdingShear = meanOver(run, r2hStart - 2.5, r2hStart - 0.5,
                            [](const TelemetryRecord& r) { return r.robots[0].tangentialForce; });
  f.pullStart = firstTime(run, r2hStart, [](const TelemetryRecord& r) {
    return r.receiverPhase == static_cast<std::uint8_t>(sim::HumanReceiver::Phase::Pulling);
  });
  f.robotReleased =
      firstTime(run, transitionTime(run, "R2H", "Release"),
                [](const TelemetryRecord& r) { return r.robots[0].trueGripForce < 0.03; });
  for (const TelemetryRecord& r : run.records) {
    if (r.time >= f.robotReleased) {
      f.supportAtRelease = r.receiverHandSupport / r.objectWeight;
      break;
    }
  }
  return f;
}

ScenarioRun runShipped(const std::string& file, double duration) {
  sim::ScenarioSpec spec = testing::shippedScenario(file);
  spec.duration = duration;  // the handovers are over well before the file's 60 s
  return testing::runScenario(spec, testing::defaultParameters(), 1);
}

// The H2R servo phase goes through the eye-in-hand camera (docs/method.md §4): Init → Grasp when
// the vision output says the grasp is reached (t ≥ t_f of Eq. 5 and ‖e‖ < ε_v), ‖e‖ starts at 0
// (T(0) = I) and rises to one clear maximum while the reference runs, then falls below ε_v.
void expectServoPhaseThroughTheCamera(const ScenarioRun& run, const char* name) {
  const core::ControlParameters parameters = testing::defaultParameters();
  const RuntimeEvent* grasp = nullptr;
  for (const RuntimeEvent& e : run.events) {
    if (e.kind == RuntimeEvent::Kind::Transition && std::string(e.transition.to) == "Grasp") {
      grasp = &e;
      break;
    }
  }
  ASSERT_NE(grasp, nullptr) << "H2R never reached Grasp";
  const double errorAtGrasp = grasp->transition.value("|e|");
  std::printf("%s: Init > Grasp at %.3f s, |e| = %.3f mm\n", name, grasp->time, 1e3 * errorAtGrasp);
  EXPECT_LT(errorAtGrasp, parameters.servoTolerance);  // ε_v = 2 mm
  // The Init ticks with a vision output, and the tick of the transition.
  std::vector<const TelemetryRecord*> servo;
  const TelemetryRecord* atGrasp = nullptr;
  for (const TelemetryRecord& r : run.records) {
    if (r.time < grasp->time && r.robots[0].visionFrames > 0) servo.push_back(&r);
    if (r.time == grasp->time) atGrasp = &r;
  }
  ASSERT_NE(atGrasp, nullptr);
  EXPECT_TRUE(atGrasp->robots[0].visionGraspReached);
  EXPECT_TRUE(atGrasp->robots[0].visionValid);
  EXPECT_TRUE(atGrasp->robots[0].servoTrajectoryEnded);
  EXPECT_DOUBLE_EQ(atGrasp->robots[0].servoError, errorAtGrasp);
  ASSERT_GT(servo.size(), 100u);
  // Lockstep: every frame's output arrives on time, so none is ever stale.
  EXPECT_EQ(run.records.back().robots[0].visionStaleTicks, 0u);
  EXPECT_EQ(servo.front()->robots[0].servoError, 0.0);  // e(0) = 0
  // Vision frames keep coming at the camera rate (30 Hz) through Init.
  const double frames =
      servo.back()->robots[0].visionFrames - servo.front()->robots[0].visionFrames;
  EXPECT_NEAR(frames / (servo.back()->time - servo.front()->time), 30.0, 1.5);
  std::size_t peak = 0;
  for (std::size_t k = 0; k < servo.size(); ++k) {
    if (servo[k]->robots[0].servoError > servo[peak]->robots[0].servoError) peak = k;
  }
  const double peakError = servo[peak]->robots[0].servoError;
  const double start = servo.front()->time;
  EXPECT_GT(peakError, 10.0 * parameters.servoTolerance);  // a real approach, not a jitter
  // The maximum comes while the reference runs (t_f), not at the start or the end.
  EXPECT_GT(servo[peak]->time - start, 0.3);
  EXPECT_LT(servo[peak]->time - start, parameters.servoTrajectoryTime + 0.5);
  // Rising up to the maximum (up to measurement noise and the giver's turn), ...
  for (std::size_t k = 1; k <= peak; ++k) {
    EXPECT_GE(servo[k]->robots[0].servoError, servo[k - 1]->robots[0].servoError - 0.003)
        << "t=" << servo[k]->time;
  }
  // ... then below half the maximum for the last second before the grasp (the giver's move
  // at 5 s shows as a bump smaller than the approach's maximum).
  for (std::size_t k = peak; k < servo.size(); ++k) {
    EXPECT_LT(servo[k]->robots[0].servoError, peakError + 1e-12);
    if (servo[k]->time > grasp->time - 1.0) {
      EXPECT_LT(servo[k]->robots[0].servoError, 0.5 * peakError) << "t=" << servo[k]->time;
    }
  }
}

const std::vector<std::string> kH2rThenR2h{
    "H2R:Init>Grasp",   "H2R:Grasp>MoveBack",  "H2R:MoveBack>Holding",
    "R2H:Init>Wait",    "R2H:Wait>Sharing",    "R2H:Sharing>Wait",
    "R2H:Wait>Sharing", "R2H:Sharing>Release", "R2H:Release>End"};

class H2rThenR2h : public ::testing::TestWithParam<const char*> {};

TEST_P(H2rThenR2h, PaperSequenceWithSafePassingAndRelease) {
  const ScenarioRun run = runShipped(GetParam(), 29.0);
  // The FSM sequence of paper §4.2: the receiver shares, withdraws (back to Wait by Eq. 15),
  // shares again and pulls (Eq. 16); the touches before never start Sharing.
  EXPECT_EQ(transitionsOf(run, 0), kH2rThenR2h);
  EXPECT_FALSE(run.dropped);
  expectServoPhaseThroughTheCamera(run, GetParam());
  const HandoverFacts f = factsOf(run);
  // Passing (cue → full load on the robot) ≈ 400 ms in the paper: within 0.2–0.8 s.
  EXPECT_GT(f.giverReleased - f.cue, 0.2);
  EXPECT_LT(f.giverReleased - f.cue, 0.8);
  // Release ≈ 360 ms after the pull cue in the paper: within 0.2–0.8 s.
  EXPECT_GT(f.robotReleased - f.pullStart, 0.2);
  EXPECT_LT(f.robotReleased - f.pullStart, 0.8);
  // No premature release: the receiver carries at least 90% of the weight when the robot opens.
  EXPECT_GT(f.supportAtRelease, 0.9);
  // After the release the receiver holds the object.
  EXPECT_EQ(run.records.back().receiverPhase,
            static_cast<std::uint8_t>(sim::HumanReceiver::Phase::Holding));
  // The first Sharing comes with the first share (6 s into the receiver's timeline), not with
  // the touches before it.
  EXPECT_GT(transitionTime(run, "R2H", "Sharing") - transitionTime(run, "R2H", "Wait"), 5.5);
}

INSTANTIATE_TEST_SUITE_P(ObjectsABC, H2rThenR2h,
                         ::testing::Values("h2r_r2h_object_A.json", "h2r_r2h_object_B.json",
                                           "h2r_r2h_object_C.json"));

// The world's human giver lets go on the robot's cue, not on the grasp: with no MoveBack (a
// 0 m move) it keeps holding. What keeps it so is its 1.5 N threshold (a threshold half as high
// lets the givers of B and C go without any MoveBack); the 0.1 s in which it puts what it feels
// down to the robot's contact only matters for the first ticks.
class H2rGiverWaitsForTheCue : public ::testing::TestWithParam<const char*> {};

// ... and with the cue it feels the 5 mm MoveBack while the robot makes it (0.1 s): its hand is
// off a reaction time and an opening later (paper: ≈ 0.4 s from the cue to the full load). A
// slower move is felt later and makes the passing slower (docs/results.md).
TEST_P(H2rGiverWaitsForTheCue, FeelsTheMoveBackWhileTheRobotMakesIt) {
  sim::ScenarioSpec spec = testing::shippedScenario(GetParam());
  spec.duration = 10.0;
  const core::ControlParameters parameters = testing::defaultParameters();
  const ScenarioRun run = testing::runScenario(spec, parameters, 10);
  const HandoverFacts f = factsOf(run);  // f.cue: MoveBack entered; f.giverReleased: hand off
  ASSERT_FALSE(std::isnan(f.cue));
  const double felt = firstTime(run, 0.0, [](const TelemetryRecord& r) {
    return r.giverPhase >= static_cast<std::uint8_t>(sim::HumanGiver::Phase::Reacting);
  });
  ASSERT_FALSE(std::isnan(felt));
  ASSERT_FALSE(std::isnan(f.giverReleased));
  EXPECT_GT(felt, f.cue);
  EXPECT_LT(felt - f.cue, parameters.moveBackDuration + 0.02);
  EXPECT_LT(f.giverReleased - f.cue, 0.6);
  EXPECT_FALSE(run.dropped);
}

TEST_P(H2rGiverWaitsForTheCue, NoMoveBackNoRelease) {
  sim::ScenarioSpec spec = testing::shippedScenario(GetParam());
  spec.duration = 10.0;  // with the cue the giver's hand is off at ≈ 8.9 s
  core::ControlParameters parameters = testing::defaultParameters();
  parameters.moveBackDistance = 0.0;
  const ScenarioRun run = testing::runScenario(spec, parameters, 10);
  ASSERT_FALSE(std::isnan(transitionTime(run, "H2R", "MoveBack")));  // the robot did grasp
  for (const TelemetryRecord& r : run.records) {
    EXPECT_LT(r.giverPhase, static_cast<std::uint8_t>(sim::HumanGiver::Phase::Reacting))
        << "t=" << r.time;
  }
  EXPECT_FALSE(run.dropped);
}

INSTANTIATE_TEST_SUITE_P(ObjectsABC, H2rGiverWaitsForTheCue,
                         ::testing::Values("h2r_r2h_object_A.json", "h2r_r2h_object_B.json",
                                           "h2r_r2h_object_C.json"));

// k_cue (ours) in the world: the floor set at the MoveBack cue lasts through the
// giver's hand-off — though Holding ("load stable") comes before it — because the robot feels the
// hand-off in its own f_z^w, and ends within T_h after it, before the time-out T_w.
class H2rCueFloor : public ::testing::TestWithParam<const char*> {};

TEST_P(H2rCueFloor, LastsThroughTheGiversHandOffAndEndsAfterIt) {
  sim::ScenarioSpec spec = testing::shippedScenario(GetParam());
  spec.duration = 11.0;
  core::ControlParameters parameters = testing::defaultParameters();
  // The robot carries 1/6 or less of the weight at the cue (A: f_nLS 0.8 N, the whole weight's
  // settled reference 4.7 N).
  parameters.cueLoadFactor = 10.0;  // the top of its range
  const ScenarioRun run = testing::runScenario(spec, parameters, 10);
  const HandoverFacts f = factsOf(run);
  const double holding = transitionTime(run, "H2R", "Holding");
  ASSERT_FALSE(std::isnan(f.cue));
  ASSERT_FALSE(std::isnan(f.giverReleased));
  ASSERT_FALSE(std::isnan(holding));
  EXPECT_LT(holding, f.giverReleased);  // what the floor must outlive
  // The records come at the gripper's 50 Hz, the cue's f_nLS at 500 Hz: the floor is read
  // off the reference it keeps from the cue until just after the hand is off …
  double floor = INFINITY;
  for (const TelemetryRecord& r : run.records) {
    if (r.time > f.cue + 0.02 && r.time <= f.giverReleased + 0.05) {
      floor = std::min(floor, r.robots[0].gripReference);
    }
  }
  // … which is well above what the whole weight needs once it has settled (without the floor the
  // reference follows the shared load's f_nLS and its noise down to ≈ that).
  const double settled =
      meanOver(run, f.giverReleased + 1.0, f.giverReleased + 1.5,
               [](const TelemetryRecord& r) { return r.robots[0].gripReference; });
  std::printf("%s: floor %.2f N (settled %.2f N), cue %.3f s, Holding %.3f s, hand off %.3f s\n",
              GetParam(), floor, settled, f.cue, holding, f.giverReleased);
  EXPECT_GT(floor, 1.5 * settled);
  double floorEnd = NAN;
  for (const TelemetryRecord& r : run.records) {
    if (r.time > f.giverReleased + 0.05 && r.robots[0].gripReference < 0.8 * floor) {
      floorEnd = r.time;
      break;
    }
  }
  ASSERT_FALSE(std::isnan(floorEnd)) << "the floor never ended";
  EXPECT_LT(floorEnd, f.giverReleased + parameters.cueHoldTime + 0.1);
  EXPECT_LT(floorEnd, f.cue + parameters.cueWaitTime);  // ended by the hand-off, not the time-out
  EXPECT_FALSE(run.dropped);
}

INSTANTIATE_TEST_SUITE_P(ObjectsABC, H2rCueFloor,
                         ::testing::Values("h2r_r2h_object_A.json", "h2r_r2h_object_B.json",
                                           "h2r_r2h_object_C.json"));

// Issue 13's goal with our step beyond the paper that meets it, off by default — τ_relax 0.3 s
// (SA dynamic's reference falls with that time constant): the receiver is never under the
// plant's true minimum while it holds the object alone, the object turns less than 0.05 rad in its
// fingers, and the passing stays within the 0.6 s of the defaults' test above. The seeds are runs
// the paper's method (τ_relax 0) leaves under it for 0.03–0.11 s, as the load's swing after the
// hand-off outruns the gripper; A seed 5 is also under it with τ_relax 0.1 s (16 ms).
struct ObjectAndSeed {
  const char* scenario;
  std::uint64_t seed;
};

void PrintTo(const ObjectAndSeed& p, std::ostream* os) {
  *os << p.scenario << " seed " << p.seed;
}

class H2rBeyondThePaper : public ::testing::TestWithParam<ObjectAndSeed> {};

// fsm.giver_load_abort_time as docs/results.md measures it (R2R).
constexpr double kGiverLoadAbortTime = 1.5;

double metricOf(const RunResult& run, const std::string& key) {
  for (const MetricValue& m : run.metrics) {
    if (m.key == key) return m.value;
  }
  return NAN;
}

TEST_P(H2rBeyondThePaper, NeverUnderTheTrueMinimumAndTurnsUnderTheGoal) {
  sim::ScenarioSpec spec = testing::shippedScenario(GetParam().scenario);
  spec.seed = GetParam().seed;
  spec.duration = 13.5;  // H2R and the carry; R2H's Init starts ≈ 11.5 s
  core::ControlParameters parameters = testing::defaultParameters();
  parameters.gripRelaxTime = 0.3;
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(parameters.pressureExponent);
  const RunResult run = runScenarioOnce(spec, parameters, curves);
  const double below = metricOf(run, "h2r.receiver.time_below_min_grip_s");
  const double turn = metricOf(run, "h2r.receiver.peak_slip_angle_rad");
  const double passing = metricOf(run, "h2r.release_latency_s");
  std::printf("%s seed %d: under the true minimum %.3f s, peak turn %.4f rad, passing %.3f s\n",
              GetParam().scenario, static_cast<int>(GetParam().seed), below, turn, passing);
  ASSERT_FALSE(run.phases.empty());
  EXPECT_TRUE(run.phases[0].success);
  EXPECT_EQ(below, 0.0);
  EXPECT_LT(turn, 0.05);
  EXPECT_LT(passing, 0.6);
}

INSTANTIATE_TEST_SUITE_P(ObjectsABC, H2rBeyondThePaper,
                         ::testing::Values(ObjectAndSeed{"h2r_r2h_object_A.json", 2},
                                           ObjectAndSeed{"h2r_r2h_object_A.json", 5},
                                           ObjectAndSeed{"h2r_r2h_object_B.json", 13},
                                           ObjectAndSeed{"h2r_r2h_object_B.json", 36},
                                           ObjectAndSeed{"h2r_r2h_object_C.json", 3},
                                           ObjectAndSeed{"h2r_r2h_object_C.json", 13}),
                         [](const ::testing::TestParamInfo<ObjectAndSeed>& info) {
                           // "h2r_r2h_object_A.json", 2 → "A_seed2"
                           const std::string file = info.param.scenario;
                           return file.substr(file.rfind('_') + 1, 1) + "_seed" +
                                  std::to_string(info.param.seed);
                         });

// A world whose twist has passed to the force couple of the two grasps before the release
// (stiff giver pads, docs/method.md §9.4): the paper's giver (Eq. 18, an angle) lets go and
// the box turns in the receiver's fingers — a failure by the score; with the giver's load
// abort (ours) it aborts on the load outside its contracted LS, the receiver regrasps, and
// the second release succeeds.
TEST(EndToEnd, AForceDominatedR2rReleaseTurnsInTheReceiverWithoutTheLoadAbort) {
  sim::ScenarioSpec spec = testing::shippedScenario("robustness/r2r_giver_pads_2e8.json");
  spec.duration = 62.0;  // seed 1: the giver has let go by ≈ 55.4 s
  core::ControlParameters parameters = testing::defaultParameters();
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(parameters.pressureExponent);
  const RunResult run = runScenarioOnce(spec, parameters, curves);
  ASSERT_EQ(run.phases.size(), 1u);
  EXPECT_EQ(run.phases[0].aborts, 0);
  EXPECT_EQ(run.failure, FailureKind::TurnedInReceiver);
  EXPECT_GT(metricOf(run, "r2r.receiver.turn_after_release_rad"), 0.5);
  EXPECT_FALSE(run.phases[0].dropped);
}

TEST(EndToEnd, AForceDominatedR2rReleaseAbortsAndRegraspsWithTheLoadAbort) {
  sim::ScenarioSpec spec = testing::shippedScenario("robustness/r2r_giver_pads_2e8.json");
  spec.duration = 105.0;  // seed 1: the second release is over by ≈ 100 s
  core::ControlParameters parameters = testing::defaultParameters();
  parameters.giverLoadAbortTime = kGiverLoadAbortTime;
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(parameters.pressureExponent);
  const RunResult run = runScenarioOnce(spec, parameters, curves);
  ASSERT_EQ(run.phases.size(), 1u);
  int loadAborts = 0;
  for (const TransitionEntry& t : run.transitions) {
    if (std::string(t.guard) == "load outside kappa LS") ++loadAborts;
  }
  EXPECT_EQ(loadAborts, 1);
  EXPECT_EQ(run.phases[0].aborts, 1);
  EXPECT_EQ(run.phases[0].regrasps, 1);
  EXPECT_TRUE(run.success) << failureKindName(run.failure);
  EXPECT_LT(metricOf(run, "r2r.receiver.turn_after_release_rad"), 0.087);
}

TEST(EndToEnd, FullBottleNeedsMoreGripThanEmptyAsInThePaper) {
  // The holding figures are read from 2.5 s to 0.5 s before R2H starts (≈ 12.8 s for A and B):
  // the runs end shortly after it (the shipped files' handovers go on to ≈ 26 s).
  const HandoverFacts full = factsOf(runShipped("h2r_r2h_object_A.json", 13.5));
  const HandoverFacts empty = factsOf(runShipped("h2r_r2h_object_B.json", 13.5));
  ASSERT_FALSE(std::isnan(full.holdingGrip)) << "R2H must have started";
  ASSERT_FALSE(std::isnan(empty.holdingGrip)) << "R2H must have started";
  // Paper §4.2 / docs/method.md §7: after H2R, A: f_t ≈ 3.1 N, f_n ≈ 5 N; B: f_t ≈ 1 N, f_n ≈ 2.4
  // N.
  EXPECT_NEAR(full.holdingShear, 2.85, 0.6);
  EXPECT_NEAR(empty.holdingShear, 1.0, 0.4);
  EXPECT_GT(full.holdingGrip, 2.5);
  EXPECT_LT(full.holdingGrip, 10.0);
  EXPECT_GT(empty.holdingGrip, 1.0);
  EXPECT_LT(empty.holdingGrip, 4.0);
  EXPECT_GT(full.holdingGrip, 1.5 * empty.holdingGrip);
}

// Paper §4.3 end to end, on a plant with its own friction (docs/method.md §9): the receiver servos
// on its camera, grasps, shares and cues; the giver releases on the cue, its virtual observer (σ1 =
// 0.02 per SIA5F fingertip, §9.1) passes ψ_ϑ with grip left and it aborts — back to f_n,i with its
// own cue, then SA (§9.3); the receiver feels that cue (Eq. 19), slides 2.5 cm toward the centre
// of gravity at the sliding force over T_regrasp, shares and cues again; the second release is
// not aborted, the giver's grip reaches 0 and the receiver ends on the full load (Eq. 20),
// holding with the box turned less than 0.1 rad in its fingers, with the paper's ≈ 12.5 N (± 30 %;
// its first grasp is 4 cm from the centre of gravity, the second ≈ 1.7 cm, where the plant needs
// ≈ 12.9 N). Where this run differs from the paper (docs/method.md §9.4): the first abort comes
// ≈ 27 s into the release (paper 2 s), because the release starts from the ≈ 9 N the giver
// still holds at the first cue.
TEST(EndToEnd, RobotToRobotAbortsRegraspsAndSucceedsOnTheSecondRelease) {
  sim::ScenarioSpec spec = testing::shippedScenario("r2r_object_C.json");
  spec.duration = 94.0;  // seed 1: the giver's grip is released at ≈ 89.3 s
  const ScenarioRun run = testing::runScenario(spec, testing::defaultParameters(), 1);
  const std::vector<std::string> giver = transitionsOf(run, 1);
  const std::vector<std::string> receiver = transitionsOf(run, 0);
  const std::vector<std::string> giverExpected{"R2R giver:Init>Wait", "R2R giver:Wait>Release",
                                               "R2R giver:Release>Wait", "R2R giver:Wait>Release",
                                               "R2R giver:Release>End"};
  const std::vector<std::string> receiverExpected{
      "R2R receiver:Init>Wait", "R2R receiver:Wait>Regrasp", "R2R receiver:Regrasp>Init",
      "R2R receiver:Init>Wait", "R2R receiver:Wait>End"};
  EXPECT_EQ(giver, giverExpected);
  EXPECT_EQ(receiver, receiverExpected);
  EXPECT_FALSE(run.dropped);
  // The receiver servoed to its first grasp on its eye-in-hand camera's outputs, every one on time
  // (VisionWiring.R2rReceiverServosToItsGraspThroughTheCamera looks at the servo phase).
  EXPECT_GT(run.records.back().robots[0].visionFrames, 100u);
  EXPECT_EQ(run.records.back().robots[0].visionStaleTicks, 0u);

  // The giver's release starts on the receiver's cue, while the receiver is cueing; f_n,i is the
  // grip then, and the abort (Eq. 18) leaves grip on the object.
  std::vector<const RuntimeEvent*> releases;
  const RuntimeEvent* abort = nullptr;
  const RuntimeEvent* end = nullptr;
  for (const RuntimeEvent& e : run.events) {
    if (e.kind != RuntimeEvent::Kind::Transition || e.robot != 1) continue;
    if (std::string(e.transition.to) == "Release") releases.push_back(&e);
    if (abort == nullptr && std::string(e.transition.guard) == "Eq. 18") abort = &e;
    if (std::string(e.transition.to) == "End") end = &e;
  }
  ASSERT_EQ(releases.size(), 2u);
  ASSERT_NE(abort, nullptr);
  ASSERT_NE(end, nullptr);
  const RuntimeEvent* release = releases[0];
  const double cueStart = firstTime(run, 0.0, [](const TelemetryRecord& r) {
    return r.robots[0].armMotion == static_cast<std::uint8_t>(core::fsm::ArmMotionKind::Cue);
  });
  const double cueSent = transitionTime(run, "R2R receiver", "Wait");
  EXPECT_GT(release->time, cueStart);  // on the cue, not on the grasp before it
  EXPECT_LT(release->time, cueSent);
  // The grasp, the cue and the release are distinct: the receiver held in SA for T_share first,
  // and the giver's SA grip followed part of the load onto the receiver's grasp.
  const double grasped = firstTime(run, 0.0, [](const TelemetryRecord& r) {
    return r.robots[0].fsmState == static_cast<std::uint8_t>(core::fsm::R2rReceiverState::Init) &&
           r.robots[0].gripMode ==
               static_cast<std::uint8_t>(core::GripMode::SlippingAvoidanceDynamic);
  });
  EXPECT_GT(cueStart - grasped, 20.0);
  const double fni = release->transition.value("f_n,i");
  EXPECT_GT(fni, 2.0);
  EXPECT_LT(fni, 11.0);  // below the ≈ 11 N it held the box alone with
  // The abort with grip left on the box, well into the ramp (see above).
  EXPECT_GT(abort->time - release->time, 1.0);
  EXPECT_LT(abort->time - release->time, 30.0);  // 100 seeds: 26.6–28.3 s (paper: 2 s)
  EXPECT_GT(abort->transition.value("f_n"), 0.5);
  EXPECT_GT(std::abs(abort->transition.value("theta_g")), 0.087);
  // During its abort cue the giver's grip reference is back at f_n,i; afterwards SA again.
  const double abortTime = abort->time;
  const auto giverAt = [&](double t) {
    for (const TelemetryRecord& r : run.records) {
      if (r.time >= t) return r.robots[1];
    }
    return run.records.back().robots[1];
  };
  EXPECT_EQ(giverAt(abortTime + 0.1).gripMode,
            static_cast<std::uint8_t>(core::GripMode::FixedForce));
  EXPECT_NEAR(giverAt(abortTime + 0.1).gripReference, fni, 1e-9);
  EXPECT_EQ(giverAt(abortTime + 0.6).gripMode,
            static_cast<std::uint8_t>(core::GripMode::SlippingAvoidanceDynamic));

  // The second release: from a grip near the giver's own need (the paper's ≈ 1.5 N and 5 s;
  // seed 1 here 2.1 N and 7.5 s), no abort; the receiver ends on the full load (Eq. 20) and
  // carries it, the box turning less than 0.1 rad in its fingers, at ≈ 14 N: within the paper's
  // 12.5 N ± 30 %, above the plant's ≈ 12.9 N.
  const double secondFni = releases[1]->transition.value("f_n,i");
  EXPECT_LT(secondFni, 4.0);
  EXPECT_LT(end->time - releases[1]->time, 15.0);
  EXPECT_GT(transitionTime(run, "R2R receiver", "End"), releases[1]->time);
  const TelemetryRecord& last = run.records.back();
  EXPECT_TRUE(last.robots[0].trueContact);
  EXPECT_LT(last.robots[1].trueGripForce, 0.03);            // the giver has let go
  EXPECT_NEAR(last.robots[0].gripForce, 12.5, 0.3 * 12.5);  // 100 seeds: 13.7–14.8 N
  // The plant's need ≈ 1.7 cm from the CoG (seed 1: 12.9 N; at 2 cm it is 14.5 N, at 4 cm ≈ 26 N).
  EXPECT_GT(last.robots[0].trueMinGripForce, 11.5);
  EXPECT_LT(last.robots[0].trueMinGripForce, 14.0);
  EXPECT_GT(last.robots[0].trueGripForce, last.robots[0].trueMinGripForce);  // it holds
  // The box's turn in the receiver's fingers from the second release on: ∫ of the plant's true
  // slip rate at the receiver's contact (what the batch metric peak_slip_angle sums per grasp).
  double turn = 0.0;
  double peakTurn = 0.0;
  double previousTime = std::numeric_limits<double>::quiet_NaN();
  for (const TelemetryRecord& r : run.records) {
    if (r.time < releases[1]->time) continue;
    if (!std::isnan(previousTime)) turn += r.robots[0].trueSlipRate * (r.time - previousTime);
    previousTime = r.time;
    peakTurn = std::max(peakTurn, std::abs(turn));
  }
  EXPECT_GT(peakTurn, 0.01);  // the load did arrive with a turn (Eq. 20's ω_r peak)
  EXPECT_LT(peakTurn, 0.1);

  // The receiver's regrasp: the fingers slide 2.5 cm along the box toward its centre of gravity
  // at the sliding force (1 N) over T_regrasp (4 s), while the giver holds the box (it moves a
  // few millimetres at most).
  const double slideStart = transitionTime(run, "R2R receiver", "Regrasp");
  const double slideEnd = transitionTime(run, "R2R receiver", "Init", 0);
  ASSERT_FALSE(std::isnan(slideStart));
  ASSERT_FALSE(std::isnan(slideEnd));
  EXPECT_NEAR(slideEnd - slideStart, 4.0, 0.1);
  const auto at = [&](double t) -> const TelemetryRecord& {
    for (const TelemetryRecord& r : run.records) {
      if (r.time >= t) return r;
    }
    return run.records.back();
  };
  const TelemetryRecord& before = at(slideStart);
  const TelemetryRecord& after = at(slideEnd);
  const double armTravel =
      std::hypot(after.robots[0].armPosition[0] - before.robots[0].armPosition[0],
                 after.robots[0].armPosition[1] - before.robots[0].armPosition[1]);
  const double objectTravel = std::hypot(after.objectPosition[0] - before.objectPosition[0],
                                         after.objectPosition[1] - before.objectPosition[1]);
  EXPECT_NEAR(armTravel, 0.025, 0.005);
  EXPECT_LT(objectTravel, 0.005);
  EXPECT_NEAR(meanOver(run, slideStart + 1.0, slideEnd - 0.5,
                       [](const TelemetryRecord& r) { return r.robots[0].gripReference; }),
              1.0, 1e-9);
  EXPECT_TRUE(at(slideEnd - 0.5).robots[0].trueContact);  // sliding, never let go
}

}  // namespace
}  // namespace handover::app
