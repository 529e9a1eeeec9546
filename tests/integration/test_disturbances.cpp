// Issue 12, disturbances: a brief push, bump or lift by a hand that does not hold the object (twice
// its weight, 0.3 s) in any in-plane direction never makes the R2H robot release it — in Wait
// (Eq. 16 armed only after T_arm in Sharing) and while the partner shares (Eq. 16 also needs the
// partner's taking action to have lasted T_on), with the default parameters.
#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>
#include <string>

#include "scenario_runner_support.hpp"

namespace handover::app {
namespace {

struct Bump {
  const char* name;
  drivers::sim::Vector2 direction;  // world plane: x horizontal (the pull direction), y up
};

// gtest names a direction by its name (not by its bytes) in the test list.
void PrintTo(const Bump& bump, std::ostream* out) {
  *out << bump.name;
}

const Bump kBumps[] = {
    {"up", {0.0, 1.0}},       {"down", {0.0, -1.0}},         {"away", {1.0, 0.0}},
    {"towards", {-1.0, 0.0}}, {"up-away", {0.7071, 0.7071}}, {"down-away", {0.7071, -0.7071}},
};

// The R2H robot holds the object of `scenario` (default the full bottle A, 0.29 kg); another hand
// bumps it at `time` after the robot presents it, with twice its weight for 0.3 s; with `share`,
// the partner carries 60 % of the weight from 1 s on and never pulls.
testing::ScenarioRun bumped(const Bump& bump, double time, bool share,
                            const core::ControlParameters& parameters,
                            const char* scenario = "h2r_r2h_object_A.json") {
  drivers::sim::ScenarioSpec spec = testing::r2hFromHoldingScenario(5.0, scenario);
  drivers::sim::HumanReceiverSpec& receiver = spec.receiver;
  receiver.withdrawals.clear();
  receiver.pull.time = -1.0;
  receiver.shares.clear();
  if (share) receiver.shares.push_back({1.0, 0.6, 0.4});
  drivers::sim::TouchEvent touch;
  touch.time = time;
  touch.force = 2.0 * spec.object.mass * 9.81 * bump.direction;
  touch.duration = 0.3;
  receiver.touches = {touch};
  return testing::runScenario(spec, parameters);
}

std::vector<std::string> guards(const testing::ScenarioRun& run) {
  std::vector<std::string> out;
  for (const RuntimeEvent& e : run.events) {
    if (e.kind == RuntimeEvent::Kind::Transition) out.emplace_back(e.transition.guard);
  }
  return out;
}

bool released(const testing::ScenarioRun& run) {
  for (const std::string& g : guards(run)) {
    if (g == "Eq. 16") return true;
  }
  return false;
}

// One test per direction (both objects): the full bottle and the lightest object (C, 0.08 kg).
class BumpDirection : public ::testing::TestWithParam<Bump> {};

TEST_P(BumpDirection, InWaitNeverReleases) {
  const Bump& bump = GetParam();
  const core::ControlParameters parameters = testing::defaultParameters();
  for (const char* scenario : {"h2r_r2h_object_A.json", "h2r_r2h_object_C.json"}) {
    const testing::ScenarioRun run = bumped(bump, 2.0, false, parameters, scenario);
    EXPECT_FALSE(released(run)) << scenario;
    EXPECT_FALSE(run.dropped) << scenario;
    std::string sequence;
    for (const std::string& g : guards(run)) sequence += g + " ";
    std::printf("bump %-9s in Wait, %s: %s\n", bump.name, scenario, sequence.c_str());
  }
}

TEST_P(BumpDirection, WhileSharingNeverReleases) {
  const Bump& bump = GetParam();
  const core::ControlParameters parameters = testing::defaultParameters();
  for (const char* scenario : {"h2r_r2h_object_A.json", "h2r_r2h_object_C.json"}) {
    const testing::ScenarioRun run = bumped(bump, 3.0, true, parameters, scenario);
    EXPECT_FALSE(released(run)) << scenario;
    EXPECT_FALSE(run.dropped) << scenario;
    // The partner did share: the robot was in Sharing when the bump came.
    bool shared = false;
    for (const std::string& g : guards(run)) shared = shared || g == "Eq. 14";
    EXPECT_TRUE(shared) << scenario;
  }
}

INSTANTIATE_TEST_SUITE_P(Disturbances, BumpDirection, ::testing::ValuesIn(kBumps),
                         [](const ::testing::TestParamInfo<Bump>& info) {
                           std::string name = info.param.name;
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

// The check that the tests above can fail: the paper's Eq. 16 alone (T_on = 0) releases on the
// upward bump while the partner shares.
TEST(Disturbances, WithoutTheOnsetTimeABumpWhileSharingReleases) {
  core::ControlParameters parameters = testing::defaultParameters();
  parameters.releaseOnsetTime = 0.0;
  EXPECT_TRUE(released(bumped(kBumps[0], 3.0, true, parameters)));
}

}  // namespace
}  // namespace handover::app
