// Slipping-velocity observer, Eqs. 9–11: at rest inside the limit surface, slip outside it,
// stiff far-CoR loads, accuracy of the integration and the reset on non-finite values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "contact/limit_surface.hpp"
#include "estimation/slip_observer.hpp"

namespace handover::core {
namespace {

const LimitSurfaceCurves& curves() {
  static const LimitSurfaceCurves table(4.0);
  return table;
}

const ContactFriction kFriction{0.85, 1.83e-3, 0.254, 3.47e8, 0.03};

SlipObserverInput inputFor(const ContactLoad& load) {
  const ContactLimitSurface ls = evaluateContact(curves(), kFriction, load, 0.0);
  return {ls.frictionTorqueBound, ls.generalizedTorque, ls.viscousCoefficient};
}

// A load at CoR c̃ that needs `needed` newtons of grip, applied with `applied` newtons.
ContactLoad loadNeeding(double cor, double needed, double applied) {
  const double tauMax =
      kFriction.mu * curves().xi() * kFriction.delta * std::pow(needed, kFriction.gamma + 1.0);
  return {applied, std::abs(curves().normalisedForce(cor)) * kFriction.mu * needed,
          -std::copysign(curves().normalisedTorque(cor) * tauMax, cor)};
}

double runFor(SlipObserver& observer, const SlipObserverInput& input, double seconds, double rate) {
  double peak = 0.0;
  const int steps = static_cast<int>(std::lround(seconds * rate));
  for (int i = 0; i < steps; ++i) {
    EXPECT_EQ(observer.step(input, 1.0 / rate), SlipObserverStatus::Ok);
    peak = std::max(peak, std::abs(observer.slipVelocity()));
  }
  return peak;
}

TEST(SlipObserver, StaysAtRestInsideTheLimitSurface) {
  for (const double cor : {-30.0, -2.0, -0.4, 0.0, 0.7, 5.0, 100.0}) {
    for (const double rate : {500.0, 1000.0}) {
      SlipObserver observer;
      const SlipObserverInput input = inputFor(loadNeeding(cor, 2.0, 3.0));
      ASSERT_LT(std::abs(input.generalizedTorque), input.frictionTorqueBound) << cor;
      EXPECT_LT(runFor(observer, input, 10.0, rate), 1e-3) << "c~=" << cor << " @" << rate;
    }
  }
}

TEST(SlipObserver, StaysBelowThresholdWhenTheLoadChangesInsideTheLimitSurface) {
  SlipObserver observer;
  double peak = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const double t = i * 0.002;
    // Load growing from 30% to 60% of what 3 N can hold, with a slow torsion swing.
    const double needed = 0.9 + 0.9 * t / 10.0;
    const double cor = 2.0 * std::sin(0.5 * t) + 0.01;
    observer.step(inputFor(loadNeeding(cor, needed, 3.0)), 0.002);
    peak = std::max(peak, std::abs(observer.slipVelocity()));
  }
  EXPECT_LT(peak, 0.05);  // ψ_ω of Eq. 20: no slip detected
}

TEST(SlipObserver, BuildsUpSlipOutsideTheLimitSurfaceInTheDirectionOfTheLoad) {
  for (const double cor : {-2.0, -0.3, 0.5, 3.0}) {
    SlipObserver observer;
    const SlipObserverInput input = inputFor(loadNeeding(cor, 3.0, 1.5));
    ASSERT_GT(std::abs(input.generalizedTorque), input.frictionTorqueBound);
    // Sliding steady state: σ0·ζ saturates at g, so ω → (y − g·sign y)/σ1.
    const double expected = (input.generalizedTorque -
                             std::copysign(input.frictionTorqueBound, input.generalizedTorque)) /
                            input.viscousCoefficient;
    runFor(observer, input, 0.5, 500.0);
    EXPECT_GT(std::abs(observer.slipVelocity()), 0.5 * std::abs(expected)) << cor;
    EXPECT_EQ(std::signbit(observer.slipVelocity()), std::signbit(input.generalizedTorque)) << cor;
    runFor(observer, input, 5.0, 500.0);
    EXPECT_NEAR(observer.slipVelocity(), expected, 0.02 * std::abs(expected)) << cor;
  }
}

TEST(SlipObserver, StiffFarCorStaysStableAndSettlesOnTheQuasiSteadyVelocity) {
  SlipObserver observer;
  const SlipObserverInput input = inputFor(ContactLoad{1.0, 1.5, 0.0});  // pure translation
  ASSERT_GT(input.viscousCoefficient * 4000.0 * 0.002, 100.0);           // l·σ1·h ≫ 1
  runFor(observer, input, 2.0, 500.0);
  EXPECT_TRUE(observer.lastStepImplicit());
  const double expected =
      (std::abs(input.generalizedTorque) - input.frictionTorqueBound) / input.viscousCoefficient;
  EXPECT_NEAR(std::abs(observer.slipVelocity()), expected, 0.02 * expected);
}

TEST(SlipObserver, LoopRateIntegrationAgreesWithAFineReference) {
  const SlipObserverInput input = inputFor(loadNeeding(0.8, 2.0, 1.6));
  SlipObserver atLoopRate;
  SlipObserver reference;
  for (int i = 0; i < 500; ++i) {
    atLoopRate.step(input, 0.002);
    for (int j = 0; j < 100; ++j) reference.step(input, 0.002 / 100);
  }
  EXPECT_NEAR(atLoopRate.slipVelocity(), reference.slipVelocity(),
              0.01 * std::abs(reference.slipVelocity()));
}

TEST(SlipObserver, NonFiniteInputResetsAndReports) {
  SlipObserver observer;
  runFor(observer, inputFor(loadNeeding(0.5, 3.0, 1.5)), 0.5, 500.0);
  ASSERT_GT(std::abs(observer.slipVelocity()), 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(observer.step({nan, 0.0, 0.0}, 0.002), SlipObserverStatus::ResetNonFiniteInput);
  EXPECT_DOUBLE_EQ(observer.slipVelocity(), 0.0);
  EXPECT_FALSE(observer.started());
  EXPECT_EQ(observer.step({1e-2, std::numeric_limits<double>::infinity(), 0.0}, 0.002),
            SlipObserverStatus::ResetNonFiniteInput);
  EXPECT_EQ(observer.step({1e-2, 0.0, 0.0}, nan), SlipObserverStatus::ResetNonFiniteInput);
  // After the reset it starts again from ζ = y/σ0 and works as before.
  EXPECT_EQ(observer.step({1e-2, 5e-3, 1e-2}, 0.002), SlipObserverStatus::Ok);
  EXPECT_NEAR(observer.bristleState(), 5e-3 / 50.0, 1e-9);
}

TEST(SlipAngleIntegrator, IntegratesTheVirtualVelocityAndResets) {
  SlipAngleIntegrator angle;
  for (int i = 0; i < 500; ++i) angle.step(0.1, 0.002);
  EXPECT_NEAR(angle.angle(), 0.1, 1e-12);
  angle.step(std::numeric_limits<double>::quiet_NaN(), 0.002);
  EXPECT_NEAR(angle.angle(), 0.1, 1e-12);
  angle.reset();
  EXPECT_DOUBLE_EQ(angle.angle(), 0.0);
}

}  // namespace
}  // namespace handover::core
