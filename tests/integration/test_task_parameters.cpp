// The parameters a run is given are the ones its controller uses: the limit-surface table of the
// robots' estimators follows contact.pressure_exponent (docs/method.md §1, k), whatever table the
// caller shares (the headless runner, studies and the window share one between runs); and every
// schema key set to another value is, read back from the running controller's parts (estimator,
// grip controller, state machines), that value — built for a run (headless, the window), adopted
// live (the worker's snapshot), replayed (a recording's sidecar).
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "app/config/parameter_schema.hpp"
#include "app/headless/recording_observer.hpp"
#include "app/recording/replay.hpp"
#include "build_paths.hpp"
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
  EXPECT_NEAR(hertzTask.estimator(0).curves().xi(), 0.5890,
              1e-4);  // ξ at k = 2 (docs/method.md §1)
  EXPECT_NE(&hertzTask.estimator(0).curves(), shared.get());

  core::ControlParameters defaults = testing::defaultParameters();
  ASSERT_EQ(defaults.pressureExponent, 4.0);
  const SimHandoverTask defaultTask(spec, defaults, shared);
  EXPECT_EQ(&defaultTask.estimator(0).curves(), shared.get());  // the shared table, not a copy
  EXPECT_NEAR(defaultTask.estimator(0).curves().xi(), 0.6354, 1e-4);  // ξ at k = 4
}

// What the controller's parts use for a key: the estimator's and grip controller's own parameters
// where they take it, the state machines' copy for the rest (all four must hold it).
double readBack(const RobotController& c, const core::ParameterBinding& binding) {
  const core::GraspEstimatorParameters& e = c.estimator().parameters();
  const core::GripControllerParameters& g = c.gripController().parameters();
  static const std::map<std::string, std::function<double(const core::GraspEstimatorParameters&,
                                                          const core::GripControllerParameters&,
                                                          const RobotController&)>>
      parts{
          {"contact.pressure_exponent",
           [](auto&, auto&, const RobotController& r) {
             return r.estimator().curves().constants().exponent;
           }},
          {"contact.radius_exponent", [](auto& e, auto&, auto&) { return e.friction.gamma; }},
          {"contact.static_margin", [](auto& e, auto&, auto&) { return e.staticMargin; }},
          {"contact.threshold", [](auto& e, auto&, auto&) { return e.friction.contactThreshold; }},
          {"observer.gain", [](auto& e, auto&, auto&) { return e.observer.gain; }},
          {"observer.bristle_stiffness",
           [](auto& e, auto&, auto&) { return e.observer.bristleStiffness; }},
          {"observer.virtual_friction_scale",
           [](auto& e, auto&, auto&) { return e.virtualFrictionScale; }},
          {"sensor.guard_filter_time", [](auto& e, auto&, auto&) { return e.guardFilterTime; }},
          {"grip.proportional_gain", [](auto&, auto& g, auto&) { return g.proportionalGain; }},
          {"grip.integral_gain", [](auto&, auto& g, auto&) { return g.integralGain; }},
          {"grip.integrator_dc_gain", [](auto&, auto& g, auto&) { return g.integratorDcGain; }},
          {"grip.min_force", [](auto&, auto& g, auto&) { return g.minForce; }},
          {"grip.max_force", [](auto&, auto& g, auto&) { return g.maxForce; }},
          {"grip.pivot_filter", [](auto&, auto& g, auto&) { return g.pivotFilterAt500Hz; }},
          {"grip.release_rate", [](auto&, auto& g, auto&) { return g.releaseRate; }},
          {"grip.sliding_force", [](auto&, auto& g, auto&) { return g.slidingForce; }},
      };
  const double machines = c.h2r().parameters().*binding.member;
  EXPECT_EQ(c.r2h().parameters().*binding.member, machines) << binding.key;
  EXPECT_EQ(c.giver().parameters().*binding.member, machines) << binding.key;
  EXPECT_EQ(c.receiver().parameters().*binding.member, machines) << binding.key;
  const auto part = parts.find(std::string(binding.key));
  if (part == parts.end()) return machines;
  EXPECT_EQ(part->second(e, g, c), machines) << binding.key << ": the part and the machines differ";
  return part->second(e, g, c);
}

// A value of the key's range other than its default (toward the minimum, so that an upper limit
// such as grip.max_force stays within the device's).
double otherValue(const ParameterSpec& spec) {
  if (spec.defaultValue > spec.min) return spec.defaultValue - 0.5 * (spec.defaultValue - spec.min);
  return spec.defaultValue + 0.5 * (spec.max - spec.defaultValue);
}

TEST(TaskParameters, EverySchemaKeyIsTheValueTheRunningControllerUses) {
  const ParameterSchema schema = ParameterSchema::load(QString::fromUtf8(HANDOVER_RESOURCE_DIR) +
                                                       QStringLiteral("/parameters.json"));
  const drivers::sim::ScenarioSpec spec = testing::r2hFromHoldingScenario(1.0);
  const auto shared = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  int checked = 0;
  for (const core::ParameterBinding& binding : core::parameterBindings()) {
    const ParameterSpec* key = schema.find(binding.key);
    ASSERT_NE(key, nullptr) << binding.key;
    core::ControlParameters parameters = schema.defaults();
    const double value = otherValue(*key);
    ASSERT_NE(value, parameters.*binding.member) << binding.key;
    parameters.*binding.member = value;
    SCOPED_TRACE(std::string(binding.key) + " = " + std::to_string(value));
    // Built with it (the headless runner, a study, the window's run).
    const SimHandoverTask built(spec, parameters, shared);
    EXPECT_DOUBLE_EQ(readBack(built.controller(0), binding), value);
    // Adopted live (the worker's parameter snapshot), on a task built with the defaults.
    SimHandoverTask adopted(spec, schema.defaults(), shared);
    adopted.adopt(parameters, 1);
    if (binding.key != "contact.pressure_exponent") {  // k is not live: its table is built once
      EXPECT_DOUBLE_EQ(readBack(adopted.controller(0), binding), value);
    }
    // Replayed: the recording's sidecar with these parameters configures the same controller.
    const RunMetadata metadata = recordingMetadata(spec, parameters, QStringLiteral("r2h.json"));
    const RecordedRobot replayed(shared, metadata.parameters, metadata, 0);
    EXPECT_DOUBLE_EQ(readBack(replayed.controller(), binding), value);
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(schema.parameters().size()));
}

}  // namespace
}  // namespace handover::app
