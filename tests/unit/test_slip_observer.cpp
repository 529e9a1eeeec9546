// Slipping-velocity observer, Eqs. 9–11: at rest inside the limit surface, slip outside it,
// stiff far-CoR loads, accuracy of the integration, noise-sized loads, and the reset on
// non-finite values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "core/contact/limit_surface.hpp"
#include "core/estimation/slip_observer.hpp"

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

// Noise-sized loads (a fingertip that reads only noise: g near its floor, y jumping in and out
// of the limit surface every sample) never make ω run away: it stays within its quasi-steady
// bound (|y| + g)/σ1 (and with σ1 = 0 the bound of its acceleration). With the substeps chosen
// for the step's start, one step from near rest took ω to 70 rad/s and a few more to 1e189.
TEST(SlipObserver, NoiseSizedLoadsNeverMakeTheSlipVelocityRunAway) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double boundScale = std::pow(10.0, -3.0 + 2.0 * unit(rng));   // 1e-3 … 0.1 N·m
    const double torqueScale = std::pow(10.0, -3.0 + 2.0 * unit(rng));  // 1e-3 … 0.1 N·m
    const double viscous = std::pow(10.0, -4.0 + 3.0 * unit(rng));      // 1e-4 … 0.1
    SlipObserver observer;
    const double limit = (torqueScale + boundScale) / viscous;
    for (int k = 0; k < 500; ++k) {
      const SlipObserverInput input{boundScale * unit(rng), torqueScale * (2.0 * unit(rng) - 1.0),
                                    viscous};
      ASSERT_EQ(observer.step(input, 0.002), SlipObserverStatus::Ok) << trial << " " << k;
      ASSERT_LE(std::abs(observer.slipVelocity()), 1.5 * limit) << trial << " " << k;
    }
  }
  // Without a viscous term (σ1 = 0: no fingertip in contact) nothing bounds ω but Eq. 10's
  // acceleration l·(|y| − g) per second: over 500 samples at most 500·h·l·(|y| + g). The substep
  // count of such a stiff step once overflowed an int and took a single RK4 step (1e189 rad/s).
  for (int trial = 0; trial < 100; ++trial) {
    const double boundScale = std::pow(10.0, -3.0 + 2.0 * unit(rng));
    const double torqueScale = std::pow(10.0, -3.0 + 2.0 * unit(rng));
    SlipObserver observer;
    const double limit = 500 * 0.002 * 4000.0 * (torqueScale + boundScale);
    for (int k = 0; k < 500; ++k) {
      const SlipObserverInput input{boundScale * unit(rng), torqueScale * (2.0 * unit(rng) - 1.0),
                                    0.0};
      ASSERT_EQ(observer.step(input, 0.002), SlipObserverStatus::Ok) << trial << " " << k;
      ASSERT_LE(std::abs(observer.slipVelocity()), limit) << trial << " " << k;
    }
  }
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

// Eq. 18 in the most favourable case for the virtual angle: a giver whose torsional load stays
// exactly on its real LS (pure torsion, c̃ ≈ 0, the smallest σ1) while the release ramp lowers
// its grip at 0.3 N/s. The virtual observer (μ·κ) then slips at about (1 − κ)·g/σ1, and g/σ1
// barely depends on the grip (∝ f_n^0.24), so ϑ_g grows at a rate set by the fingertip's δ and
// β_a alone. Returns ϑ_g when the grip reaches the contact threshold and the time it first passed
// ψ_ϑ (NaN if never).
struct ReleaseAngle {
  double finalAngle = 0.0;
  double timeToThreshold = std::numeric_limits<double>::quiet_NaN();
};
ReleaseAngle virtualAngleOverRelease(const ContactFriction& real, double startGrip, double kappa) {
  ContactFriction virtualFriction = real;
  virtualFriction.mu *= kappa;
  SlipObserver observer;
  SlipAngleIntegrator angle;
  const double period = 0.002;
  ReleaseAngle result;
  for (double t = 0.0;; t += period) {
    const double grip = startGrip - 0.3 * t;  // f_n, sum of both fingers
    const double finger = 0.5 * grip;
    if (finger < real.contactThreshold) break;
    const double torsion =
        real.mu * curves().xi() * real.delta * std::pow(finger, real.gamma + 1.0);  // τ_nmax
    const ContactLimitSurface f0 =
        evaluateContact(curves(), virtualFriction, {finger, 0.0, torsion}, 0.0);
    const ContactLimitSurface f1 =
        evaluateContact(curves(), virtualFriction, {finger, 0.0, -torsion}, 0.0);
    observer.step({f0.frictionTorqueBound + f1.frictionTorqueBound,
                   f0.generalizedTorque - f1.generalizedTorque,
                   f0.viscousCoefficient + f1.viscousCoefficient},
                  period);
    angle.step(observer.slipVelocity(), period);
    if (std::isnan(result.timeToThreshold) && std::abs(angle.angle()) > 0.087) {
      result.timeToThreshold = t;
    }
  }
  result.finalAngle = std::abs(angle.angle());
  return result;
}

TEST(VirtualSlipAngle, TableOneFingertipsDecideWhetherEq18CanFireDuringARelease) {
  // Object C with the SIA5F giver's fingertips (Table 1: μ 0.65, β_a 4.61e8, δ 4.80e-3) from the
  // paper's 11 N: even a load that never leaves the real LS gives ϑ_g ≈ 0.03 rad over the whole
  // 37 s ramp — Eq. 18 (ψ_ϑ = 0.087) cannot fire with Eq. 11's σ1 and Table 1's numbers.
  const ContactFriction sia5f{0.65, 4.80e-3, 0.254, 4.61e8, 0.03};
  const ReleaseAngle giver = virtualAngleOverRelease(sia5f, 11.0, 0.9);
  std::printf("SIA5F/C: virtual angle over the full release %.4f rad\n", giver.finalAngle);
  EXPECT_GT(giver.finalAngle, 0.01);
  EXPECT_LT(giver.finalAngle, 0.087);
  EXPECT_TRUE(std::isnan(giver.timeToThreshold));

  // The same box with the iiwa's fingertips (μ 0.57, β_a 2.61e8, δ 1.83e-3): σ1 ∝ δ⁴ is ~50×
  // smaller and ϑ_g passes ψ_ϑ within a few seconds — the time scale of the paper's abort
  // (release at 30 s, abort at 32 s).
  const ContactFriction iiwa{0.57, 1.83e-3, 0.254, 2.61e8, 0.03};
  const ReleaseAngle small = virtualAngleOverRelease(iiwa, 11.0, 0.9);
  std::printf("iiwa/C: virtual angle passes psi_theta after %.2f s\n", small.timeToThreshold);
  ASSERT_FALSE(std::isnan(small.timeToThreshold));
  EXPECT_LT(small.timeToThreshold, 6.0);
  EXPECT_GT(small.timeToThreshold, 0.5);

  // docs/method.md §9.1: the SIA5F fingertips with σ1 as the authors' constant 0.02 per fingertip
  // (objects.json "sigma1"): ϑ_g passes ψ_ϑ within seconds, as in the paper's Figure 14 — Eq. 18
  // can fire again.
  ContactFriction sia5fConstant = sia5f;
  sia5fConstant.viscousCoefficient = 0.02;
  const ReleaseAngle constant = virtualAngleOverRelease(sia5fConstant, 11.0, 0.9);
  std::printf("SIA5F/C, sigma1 0.02: virtual angle passes psi_theta after %.2f s\n",
              constant.timeToThreshold);
  ASSERT_FALSE(std::isnan(constant.timeToThreshold));
  EXPECT_LT(constant.timeToThreshold, 6.0);
  EXPECT_GT(constant.timeToThreshold, 0.5);
}

// The virtual angle of an SIA5F giver (σ1,0 0.02 per fingertip) over `duration` s of a load that
// is all force — on the real LS, 11 % over the contracted one (κ 0.9) — with only the torque
// sensor's noise (2e-4 N·m) on the torsion; `constantForEveryCor` runs σ1,0 about every CoR, as
// docs/method.md §9.1 read literally did.
double virtualAngleOfAForceLoad(bool constantForEveryCor, double duration) {
  ContactFriction virtualFriction{0.65 * 0.9, 4.80e-3, 0.254, 4.61e8, 0.03};
  virtualFriction.viscousCoefficient = 0.02;
  const double finger = 0.6;           // f_n per finger
  const double force = 0.65 * finger;  // f_t per finger: at the real LS, 11 % over the virtual
  std::mt19937 random(7);
  std::normal_distribution<double> torqueNoise(0.0, 2e-4);
  SlipObserver observer;
  SlipAngleIntegrator angle;
  const double period = 0.002;
  double largest = 0.0;
  for (double t = 0.0; t < duration; t += period) {
    const ContactLimitSurface f0 =
        evaluateContact(curves(), virtualFriction, {finger, force, torqueNoise(random)}, 0.0);
    const ContactLimitSurface f1 =
        evaluateContact(curves(), virtualFriction, {finger, force, torqueNoise(random)}, 0.0);
    const double viscous =
        constantForEveryCor ? 0.04 : f0.viscousCoefficient + f1.viscousCoefficient;
    observer.step({f0.frictionTorqueBound + f1.frictionTorqueBound,
                   f0.generalizedTorque - f1.generalizedTorque, viscous},
                  period);
    angle.step(observer.slipVelocity(), period);
    largest = std::max(largest, std::abs(angle.angle()));
  }
  return largest;
}

TEST(VirtualSlipAngle, AForceLoadWithTorsionNoiseDoesNotRandomWalkOverTheThreshold) {
  // With σ1,0 about every CoR the far CoR's side flips with the torsion's noise and ϑ_g
  // random-walks (in the R2R giver's second release, with the receiver's cue on top, past ψ_ϑ
  // within seconds); with Eq. 11's CoR factor the same load turns the contact by less than a
  // milliradian.
  const double withFactor = virtualAngleOfAForceLoad(false, 5.0);
  const double constant = virtualAngleOfAForceLoad(true, 5.0);
  std::printf("force load, 5 s: |theta_g| at most %.4f rad (CoR factor), %.4f (constant)\n",
              withFactor, constant);
  EXPECT_LT(withFactor, 0.002);
  EXPECT_GT(constant, 0.087 / 4.0);
  EXPECT_GT(constant, 50.0 * withFactor);
}

}  // namespace
}  // namespace handover::core
