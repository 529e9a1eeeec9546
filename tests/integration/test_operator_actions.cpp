// The operator at the worst moment (docs/safety.md): a Hold while the gripper closes on the bottle
// and a Resume 3.5 s later must neither lose the bottle nor stall the grasp; random operators
// (holds, resumes, e-stops, stops, threshold sliders) over A, B, C and R2R never drop the object,
// never let it slide in the fingers and never let the grip lag the load. Also the script's syntax
// and its refusals.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QDir>
#include <cmath>
#include <sstream>
#include <string>

#include "app/headless/headless_runner.hpp"
#include "app/headless/seed_batch.hpp"
#include "app/session/operator_script.hpp"
#include "scenario_runner_support.hpp"

namespace handover::app {
namespace {

using ::testing::HasSubstr;

ParameterSchema schema() {
  const QDir resources(QString::fromUtf8(HANDOVER_RESOURCE_DIR));
  return ParameterSchema::load(resources.filePath(QStringLiteral("parameters.json")));
}

double metric(const RunResult& run, const std::string& key) {
  for (const MetricValue& m : run.metrics) {
    if (m.key == key) return m.value;
  }
  ADD_FAILURE() << "no metric " << key;
  return NAN;
}

const TransitionEntry* transition(const RunResult& run, const std::string& from,
                                  const std::string& to) {
  for (const TransitionEntry& t : run.transitions) {
    if (from == t.from && to == t.to) return &t;
  }
  return nullptr;
}

// An operator's Hold at the worst moment, on the shipped H2R → R2H of object A, seed 1: Hold at
// 7.5 s (the robot is closing on the bottle: Grasp began at 7.34 s), Resume at 11 s. A closing
// that stops at the grip it had would leave the robot in Grasp at 0.5 N while the bottle slides
// through the fingers (docs/safety.md).
TEST(OperatorActions, AHoldWhileClosingAndAResumeCompleteTheGraspAndKeepTheBottle) {
  const drivers::sim::ScenarioSpec spec = testing::shippedScenario("h2r_r2h_object_A.json");
  const core::ControlParameters parameters = testing::defaultParameters();
  const OperatorScript script = OperatorScript::parse("hold@7.5,resume@11", schema(), parameters);
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  const RunResult run = runScenarioOnce(spec, parameters, curves, nullptr, nullptr, &script);

  const TransitionEntry* grasp = transition(run, "Init", "Grasp");
  ASSERT_NE(grasp, nullptr);
  ASSERT_LT(grasp->time, 7.5) << "the hold must come while the gripper closes";
  const TransitionEntry* contact = transition(run, "Grasp", "MoveBack");
  ASSERT_NE(contact, nullptr) << "the grasp never completed after the resume";
  EXPECT_GT(contact->time, 11.0);
  EXPECT_LT(contact->time, 12.5) << "the closing goes on after the resume";
  EXPECT_NE(transition(run, "MoveBack", "Holding"), nullptr);
  EXPECT_TRUE(run.success) << failureKindName(run.failure);
  EXPECT_EQ(metric(run, "h2r.fault_holds"), 1.0);  // the operator's
  EXPECT_EQ(metric(run, "h2r.receiver.grip_deficit_time_s"), 0.0);
  EXPECT_LT(metric(run, "h2r.receiver.slide_outside_release_m"), 1e-3);
  EXPECT_EQ(metric(run, "r2h.giver.grip_deficit_time_s"), 0.0);
  EXPECT_EQ(run.operatorScript, "hold@7.5,resume@11");
  for (const std::string& note : run.notes) {
    EXPECT_THAT(note, ::testing::Not(HasSubstr("overdue")));
  }
}

// Holds at the worst moments of the same run: as the fingers hit the bottle (the contact is
// confirmed at 8.28 s), while the MoveBack's couple swings it (8.6 s) and as the giver lets go
// (8.8 s), each resumed at 14 s. Slip avoidance stays on through the hold, so the grip follows
// the load it is handed; with the reference frozen instead, these runs slid 0.9 mm in the fingers
// (8.25 s) or stayed under the plant's true minimum 0.21 s (8.6 s) and 0.34 s (8.8 s).
TEST(OperatorActions, HoldsAsTheBottleArrivesKeepItWhereItIsHeld) {
  const drivers::sim::ScenarioSpec spec = testing::shippedScenario("h2r_r2h_object_A.json");
  const core::ControlParameters parameters = testing::defaultParameters();
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  for (const char* holdAt : {"8.25", "8.6", "8.8"}) {
    const OperatorScript script =
        OperatorScript::parse(std::string("hold@") + holdAt + ",resume@14", schema(), parameters);
    const RunResult run = runScenarioOnce(spec, parameters, curves, nullptr, nullptr, &script);
    EXPECT_TRUE(run.success) << holdAt << ": " << failureKindName(run.failure);
    EXPECT_EQ(metric(run, "h2r.receiver.grip_deficit_time_s"), 0.0) << holdAt;
    EXPECT_LT(metric(run, "h2r.receiver.slide_outside_release_m"), 3e-4) << holdAt;
    EXPECT_LT(metric(run, "h2r.receiver.time_below_min_grip_s"), 0.15) << holdAt;
  }
}

TEST(OperatorActions, ScriptsParseInTimeOrderAndRepeatAsText) {
  const core::ControlParameters base = testing::defaultParameters();
  const OperatorScript script = OperatorScript::parse(
      "resume@11, hold@7.5,set:fsm.lift_threshold=1.5@9,estop@20,stop@30", schema(), base);
  ASSERT_EQ(script.actions().size(), 5u);
  EXPECT_EQ(script.actions()[0].kind, OperatorAction::Kind::Hold);
  EXPECT_EQ(script.actions()[1].kind, OperatorAction::Kind::Set);
  EXPECT_DOUBLE_EQ(script.parametersAfter(1).liftThreshold, 1.5);
  EXPECT_DOUBLE_EQ(script.parametersAfter(0).liftThreshold, base.liftThreshold);
  EXPECT_EQ(script.text(), "hold@7.5,set:fsm.lift_threshold=1.5@9,resume@11,estop@20,stop@30");
  EXPECT_EQ(OperatorScript::parse(script.text(), schema(), base).text(), script.text());
}

TEST(OperatorActions, EveryMistakeInAScriptIsNamedWithWhatIsAllowed) {
  const ParameterSchema s = schema();
  const core::ControlParameters base = testing::defaultParameters();
  const auto refusal = [&](const std::string& text) {
    try {
      OperatorScript::parse(text, s, base);
    } catch (const ConfigError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(refusal("hold"), HasSubstr("item 1 \"hold\": no time; expected ACTION@TIME"));
  EXPECT_THAT(refusal("hold@7,jump@9"),
              HasSubstr("item 2 \"jump@9\": unknown action \"jump\"; allowed: hold, resume, "
                        "estop, stop, set:KEY=VALUE"));
  EXPECT_THAT(refusal("hold@-1"), HasSubstr("time \"-1\" is not a number of seconds >= 0"));
  EXPECT_THAT(refusal("set:fsm.nothing=1@2"), HasSubstr("unknown parameter \"fsm.nothing\""));
  EXPECT_THAT(refusal("set:fsm.lift_threshold=99@2"), HasSubstr("out of range; allowed ["));
  EXPECT_THAT(refusal("set:fsm.share_ratio=0.99@2"), HasSubstr("must be below fsm.withdraw_ratio"));
  EXPECT_THAT(refusal("set:loop.rate=1000@2"), HasSubstr("cannot change while a task runs"));
  EXPECT_THAT(refusal("hold@1,,resume@2"), HasSubstr("item 2 is empty"));
  // And from the command line: exit status 2, nothing run.
  std::ostringstream out, err;
  const QString resources = QString::fromUtf8(HANDOVER_RESOURCE_DIR);
  EXPECT_EQ(
      runHeadless({"--headless", "--scenario", "h2r_r2h_object_A.json", "--operator", "hold@x"},
                  resources, out, err),
      2);
  EXPECT_THAT(err.str(), HasSubstr("--operator: item 1 \"hold@x\": time \"x\""));
}

TEST(OperatorActions, ARandomOperatorIsTheSameForTheSameSeedAndStaysInRange) {
  const ParameterSchema s = schema();
  const core::ControlParameters base = testing::defaultParameters();
  EXPECT_EQ(OperatorScript::random(7, 60.0, s, base).text(),
            OperatorScript::random(7, 60.0, s, base).text());
  EXPECT_NE(OperatorScript::random(7, 60.0, s, base).text(),
            OperatorScript::random(8, 60.0, s, base).text());
  int holds = 0, resumes = 0, sets = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const OperatorScript script = OperatorScript::random(seed, 60.0, s, base);
    for (std::size_t i = 0; i < script.actions().size(); ++i) {
      const OperatorAction& a = script.actions()[i];
      holds += a.kind == OperatorAction::Kind::Hold;
      resumes += a.kind == OperatorAction::Kind::Resume;
      if (a.kind != OperatorAction::Kind::Set) continue;
      ++sets;
      const ParameterSpec* spec = s.find(a.key);
      ASSERT_NE(spec, nullptr);
      EXPECT_GE(a.value, spec->min);
      EXPECT_LE(a.value, spec->max);
      EXPECT_LT(script.parametersAfter(i).shareRatio, script.parametersAfter(i).withdrawRatio);
    }
    // Its text is a script that parses back to itself.
    EXPECT_EQ(OperatorScript::parse(script.text(), s, base).text(), script.text());
  }
  EXPECT_EQ(holds, resumes);
  EXPECT_GE(holds, 100);
  EXPECT_GT(sets, 20);
}

// A small batch of random operators on each shipped scenario: whatever the operator does, the
// object is never dropped, never slides 5 mm in the fingers outside a release, and the grip
// never lags f_nLS past the grip loop's lag (docs/results.md has larger batches).
TEST(OperatorActions, RandomOperatorsNeverLoseTheObject) {
  const auto sharedSchema = std::make_shared<const ParameterSchema>(schema());
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  for (const auto& [name, seeds, duration] :
       {std::tuple<const char*, int, double>{"h2r_r2h_object_A.json", 2, 0.0},
        {"h2r_r2h_object_B.json", 2, 0.0},
        {"h2r_r2h_object_C.json", 2, 0.0},
        {"r2r_object_C.json", 1, 60.0}}) {
    SeedBatchOptions options;
    options.scenario = testing::shippedScenario(name);
    if (duration > 0.0) options.scenario.duration = duration;  // R2R: through the regrasp
    options.parameters = testing::defaultParameters();
    options.firstSeed = 11;
    options.seeds = seeds;
    options.jobs = 2;
    options.randomOperator = true;
    options.operatorSchema = sharedSchema;
    const SeedBatchResult result = runSeedBatch(options, curves);
    ASSERT_EQ(static_cast<int>(result.runs.size()), seeds);
    const ObjectKeptSummary& kept = result.objectKept;
    EXPECT_EQ(kept.drops, 0) << name;
    EXPECT_EQ(kept.runsWithSlide, 0) << name << ": largest slide " << kept.largestSlide;
    EXPECT_EQ(kept.runsWithGripDeficit, 0)
        << name << ": " << kept.gripDeficitTime << " s, " << kept.worstGripDeficit << " N";
    for (const RunResult& run : result.runs) {
      EXPECT_FALSE(run.operatorScript.empty());
      EXPECT_NE(run.failure, FailureKind::PrematureRelease)
          << name << " seed " << run.seed << ": " << run.operatorScript;
    }
  }
}

}  // namespace
}  // namespace handover::app
