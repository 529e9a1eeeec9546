// Limit surface of docs/method.md §1: pressure constants, the normalised curves and their table,
// the CoR solver and the per-contact evaluation, including the documented special cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/contact/limit_surface.hpp"

namespace handover::core {
namespace {

const LimitSurfaceCurves& curvesK4() {
  static const LimitSurfaceCurves curves(4.0);
  return curves;
}

ContactFriction objectAFriction() {
  return ContactFriction{0.85, 1.83e-3, 0.254, 3.47e8, 0.03};
}

TEST(PressureConstants, XiForHertzQuarticAndUniformPressure) {
  EXPECT_NEAR(pressureConstants(2.0).xi, 0.5890, 5e-5);
  EXPECT_NEAR(pressureConstants(4.0).xi, 0.6354, 5e-5);
  EXPECT_NEAR(pressureConstants(1000.0).xi, 2.0 / 3.0, 1e-3);
  EXPECT_NEAR(pressureConstants(10000.0).xi, 2.0 / 3.0, 1e-4);
  // k = 2: Ξ = 3/2 exactly (Hertz: p0 = 3 f_n / (2πρ²)).
  EXPECT_NEAR(pressureConstants(2.0).forceScale, 1.5, 1e-12);
}

TEST(PressureConstants, ClosedFormsMatchQuadratureOfThePressure) {
  for (const double k : {2.0, 4.0, 8.0, 100.0}) {
    const PressureConstants c = pressureConstants(k);
    EXPECT_NEAR(integratePressureMoment(1, k), 1.0 / (2.0 * c.forceScale), 1e-6) << "k=" << k;
    EXPECT_NEAR(integratePressureMoment(2, k), c.torqueScale, 1e-6) << "k=" << k;
  }
}

TEST(PressureConstants, RejectsExponentsOutsideTheAllowedRange) {
  EXPECT_THROW(pressureConstants(0.5), std::invalid_argument);
  EXPECT_THROW(pressureConstants(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(pressureConstants(2e4), std::invalid_argument);
}

TEST(EllipticIntegrals, AgmAgreesWithTheStandardLibrary) {
  for (const double m : {0.0, 0.05, 0.3, 0.7, 0.95, 0.999, 0.999999}) {
    const CompleteEllipticIntegrals ke = completeEllipticIntegrals(m);
    EXPECT_NEAR(ke.first, std::comp_ellint_1(m), 1e-12 * std::comp_ellint_1(m)) << m;
    EXPECT_NEAR(ke.second, std::comp_ellint_2(m), 1e-12) << m;
  }
}

TEST(LimitSurfaceCurves, CheckValuesOfSpecForK4) {
  const LimitSurfaceCurves& curves = curvesK4();
  struct Check {
    double cor, force, torque;
  };
  for (const Check& check :
       {Check{0.25, -0.263, 0.949}, Check{0.5, -0.509, 0.804}, Check{1.0, -0.864, 0.403},
        Check{2.0, -0.971, 0.184}, Check{5.0, -0.995, 0.072}}) {
    EXPECT_NEAR(curves.normalisedForce(check.cor), check.force, 0.01) << "c~=" << check.cor;
    EXPECT_NEAR(curves.normalisedTorque(check.cor), check.torque, 0.01) << "c~=" << check.cor;
  }
  EXPECT_DOUBLE_EQ(curves.normalisedForce(0.0), 0.0);
  EXPECT_NEAR(curves.normalisedTorque(0.0), 1.0, 1e-12);
  EXPECT_NEAR(curves.normalisedForce(100.0), -1.0, 1e-4);
}

TEST(LimitSurfaceCurves, ForceIsOddTorqueIsEvenAndBothMonotone) {
  const LimitSurfaceCurves& curves = curvesK4();
  for (double c = 0.0; c <= 100.0; c = c * 1.07 + 0.003) {
    EXPECT_DOUBLE_EQ(curves.normalisedForce(-c), -curves.normalisedForce(c)) << c;
    EXPECT_DOUBLE_EQ(curves.normalisedTorque(-c), curves.normalisedTorque(c)) << c;
  }
  for (int i = 1; i < curves.nodeCount(); ++i) {
    const double previous = curves.nodeCor(i - 1);
    const double current = curves.nodeCor(i);
    ASSERT_GT(current, previous);
    EXPECT_LT(curves.normalisedForce(current), curves.normalisedForce(previous)) << current;
    EXPECT_LT(curves.normalisedTorque(current), curves.normalisedTorque(previous)) << current;
    EXPECT_GT(curves.sigma(current, 0.254), curves.sigma(previous, 0.254)) << current;
  }
}

TEST(LimitSurfaceCurves, InterpolationMatchesDirectQuadratureBetweenNodes) {
  const LimitSurfaceCurves& curves = curvesK4();
  for (const double c : {0.0137, 0.1234, 0.4321, 0.9876, 1.2345, 3.21, 17.3, 63.0}) {
    const NormalisedLimitLoad direct = integrateNormalisedLimitLoad(c, curves.constants());
    EXPECT_NEAR(curves.normalisedForce(c), direct.force, 3e-4) << c;
    EXPECT_NEAR(curves.normalisedTorque(c), direct.torque, 3e-4) << c;
  }
}

TEST(LimitSurfaceCurves, OtherExponentsGiveConsistentCurves) {
  for (const double k : {2.0, 50.0}) {
    const LimitSurfaceCurves curves(k);
    EXPECT_NEAR(curves.normalisedTorque(0.0), 1.0, 1e-12);
    EXPECT_NEAR(curves.normalisedForce(100.0), -1.0, 1e-3);
    EXPECT_LT(curves.normalisedTorque(5.0), 0.1);
  }
  // Uniform pressure concentrates the torque farther out: τ̃ decays more slowly than Hertz.
  const LimitSurfaceCurves hertz(2.0);
  const LimitSurfaceCurves uniform(50.0);
  EXPECT_GT(uniform.normalisedTorque(0.5), hertz.normalisedTorque(0.5));
}

// A load exactly on the LS for CoR c̃ and normal force f_n.
ContactLoad loadOnLimitSurface(const LimitSurfaceCurves& curves, const ContactFriction& friction,
                               double cor, double normalForce) {
  const double tauMax =
      friction.mu * curves.xi() * friction.delta * std::pow(normalForce, friction.gamma + 1.0);
  ContactLoad load;
  load.normalForce = normalForce;
  load.tangentialForce = std::abs(curves.normalisedForce(cor)) * friction.mu * normalForce;
  // c̃ = −sign(f̃)·sign(τ̃) with f̃ ≥ 0: a positive c̃ needs a negative torsion.
  load.torsion = -std::copysign(curves.normalisedTorque(cor) * tauMax, cor);
  return load;
}

TEST(CorSolver, RoundTripRecoversCorAndMinimumGripForce) {
  const LimitSurfaceCurves& curves = curvesK4();
  const ContactFriction friction = objectAFriction();
  int cases = 0;
  for (double magnitude = 0.01; magnitude < 99.0; magnitude *= 1.13) {
    for (const double sign : {1.0, -1.0}) {
      for (const double fn : {0.2, 1.0, 5.0, 20.0}) {
        const double cor = sign * magnitude;
        const ContactLoad load = loadOnLimitSurface(curves, friction, cor, fn);
        const ContactLimitSurface ls = evaluateContact(curves, friction, load, 0.0);
        ASSERT_EQ(ls.status, ContactStatus::Loaded);
        EXPECT_NEAR(ls.cor, cor, 1e-3 * magnitude) << "c~=" << cor << " fn=" << fn;
        EXPECT_NEAR(ls.minGripForce, fn, 1e-3 * fn) << "c~=" << cor << " fn=" << fn;
        ++cases;
      }
    }
  }
  EXPECT_GT(cases, 500);
}

TEST(CorSolver, InsideAndOutsideTheLimitSurface) {
  const LimitSurfaceCurves& curves = curvesK4();
  const ContactFriction friction = objectAFriction();
  for (const double cor : {-20.0, -1.0, -0.1, 0.3, 2.0}) {
    ContactLoad load = loadOnLimitSurface(curves, friction, cor, 3.0);
    load.normalForce = 3.3;  // more grip than the load needs
    EXPECT_TRUE(evaluateContact(curves, friction, load, 0.0).inside) << cor;
    load.normalForce = 2.7;  // less
    const ContactLimitSurface outside = evaluateContact(curves, friction, load, 0.0);
    EXPECT_FALSE(outside.inside) << cor;
    EXPECT_GT(std::abs(outside.generalizedTorque), outside.frictionTorqueBound) << cor;
  }
}

TEST(CorSolver, PureTangentialLoadNeedsCoulombForce) {
  const ContactFriction friction = objectAFriction();
  const ContactLimitSurface ls = evaluateContact(curvesK4(), friction, {4.0, 1.7, 0.0}, 0.0);
  EXPECT_EQ(ls.status, ContactStatus::Loaded);
  EXPECT_NEAR(ls.minGripForce, 1.7 / 0.85, 1e-3 * 2.0);
  EXPECT_DOUBLE_EQ(std::abs(ls.cor), LimitSurfaceCurves::kMaxCor);
  EXPECT_DOUBLE_EQ(ls.freePivotForce, 1.7 / 0.85);
}

TEST(CorSolver, PureTorsionNeedsTheTorsionalLimit) {
  const ContactFriction friction = objectAFriction();
  const double tau = 3e-3;
  const ContactLimitSurface ls = evaluateContact(curvesK4(), friction, {4.0, 0.0, tau}, 0.0);
  const double expected = std::pow(tau / (0.85 * curvesK4().xi() * 1.83e-3), 1.0 / 1.254);
  EXPECT_NEAR(ls.minGripForce, expected, 1e-9 * expected);
  EXPECT_DOUBLE_EQ(ls.cor, 0.0);
}

TEST(CorSolver, SignConventionAndClamp) {
  const ContactFriction friction = objectAFriction();
  EXPECT_LT(evaluateContact(curvesK4(), friction, {2.0, 0.5, 1e-3}, 0.0).cor, 0.0);
  EXPECT_GT(evaluateContact(curvesK4(), friction, {2.0, 0.5, -1e-3}, 0.0).cor, 0.0);
  const ContactLimitSurface nearlyPure =
      evaluateContact(curvesK4(), friction, {2.0, 1.0, 1e-12}, 0.0);
  EXPECT_LE(std::abs(nearlyPure.cor), LimitSurfaceCurves::kMaxCor);
}

TEST(CorSolver, DocumentedResultsForDegenerateInputs) {
  const ContactFriction friction = objectAFriction();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  const ContactLimitSurface noLoad = evaluateContact(curvesK4(), friction, {2.0, 0.0, 0.0}, -3.5);
  EXPECT_EQ(noLoad.status, ContactStatus::NoLoad);
  EXPECT_DOUBLE_EQ(noLoad.cor, -3.5);  // previous CoR kept
  EXPECT_DOUBLE_EQ(noLoad.minGripForce, 0.0);
  EXPECT_DOUBLE_EQ(noLoad.generalizedTorque, 0.0);

  const ContactLimitSurface noContact =
      evaluateContact(curvesK4(), friction, {0.01, 0.5, 1e-3}, 1.0);
  EXPECT_EQ(noContact.status, ContactStatus::NoContact);
  EXPECT_DOUBLE_EQ(noContact.minGripForce, 0.0);
  EXPECT_DOUBLE_EQ(noContact.frictionTorqueBound, 0.0);

  for (const ContactLoad& bad :
       {ContactLoad{nan, 1.0, 0.0}, ContactLoad{2.0, nan, 0.0}, ContactLoad{2.0, 1.0, nan},
        ContactLoad{inf, 1.0, 0.0}, ContactLoad{2.0, inf, 0.0}, ContactLoad{2.0, 1.0, -inf},
        ContactLoad{2.0, -1.0, 0.0}}) {
    const ContactLimitSurface ls = evaluateContact(curvesK4(), friction, bad, 2.0);
    EXPECT_EQ(ls.status, ContactStatus::InvalidInput);
    EXPECT_DOUBLE_EQ(ls.cor, 2.0);
    EXPECT_DOUBLE_EQ(ls.minGripForce, 0.0);
    EXPECT_TRUE(std::isfinite(ls.generalizedTorque));
  }
  // A non-finite previous CoR is not propagated.
  EXPECT_DOUBLE_EQ(evaluateContact(curvesK4(), friction, {2.0, 0.0, 0.0}, nan).cor, 0.0);
  // Solver edge cases.
  EXPECT_DOUBLE_EQ(curvesK4().solveCorMagnitude(0.0, 0.254), 0.0);
  EXPECT_DOUBLE_EQ(curvesK4().solveCorMagnitude(nan, 0.254), 0.0);
  EXPECT_DOUBLE_EQ(curvesK4().solveCorMagnitude(inf, 0.254), LimitSurfaceCurves::kMaxCor);
  EXPECT_DOUBLE_EQ(curvesK4().solveCorMagnitude(1e30, 0.254), LimitSurfaceCurves::kMaxCor);
}

TEST(ContactQuantities, Eq8AndEq11) {
  const ContactFriction friction = objectAFriction();
  const double fn = 2.5;
  const ContactLimitSurface ls = evaluateContact(curvesK4(), friction, {fn, 1.0, 2e-4}, 0.0);
  const double rho = 1.83e-3 * std::pow(fn, 0.254);
  EXPECT_NEAR(ls.contactRadius, rho, 1e-15);
  EXPECT_NEAR(ls.maxTangentialForce, 0.85 * fn, 1e-12);
  EXPECT_NEAR(ls.maxTorsion, 0.85 * curvesK4().xi() * 1.83e-3 * std::pow(fn, 1.254), 1e-15);
  EXPECT_NEAR(ls.corDistance, ls.cor * rho, 1e-15);
  EXPECT_NEAR(ls.viscousCoefficient, M_PI * std::pow(rho, 4) * 3.47e8 * (ls.cor * ls.cor + 0.5),
              1e-12);
  EXPECT_NEAR(ls.frictionTorqueBound,
              std::abs(ls.corDistance * ls.limitForce) + std::abs(ls.limitTorque), 1e-15);
  EXPECT_NEAR(ls.generalizedTorque, 2e-4 - ls.corDistance * 1.0, 1e-15);
}

TEST(ContactQuantities, ConstantSigma1IsEq11AtThePureRotationWithItsCorFactor) {
  // A fingertip's constant σ1,0 (docs/method.md §9.1) is Eq. 11 at c̃ = 0; about any other CoR it
  // grows as Eq. 11 does, so it equals Eq. 11 with the β_a that gives σ1,0 at this grip.
  const double fn = 2.5, sigma10 = 0.02;
  ContactFriction constant{0.65, 4.80e-3, 0.254, 4.61e8, 0.03};
  constant.viscousCoefficient = sigma10;
  const double rho = constant.delta * std::pow(fn, constant.gamma);
  ContactFriction equivalent = constant;
  equivalent.viscousCoefficient = 0.0;
  equivalent.viscousPerArea = sigma10 / (0.5 * M_PI * std::pow(rho, 4));
  const ContactLimitSurface torsion = evaluateContact(curvesK4(), constant, {fn, 0.0, 5e-3}, 0.0);
  EXPECT_DOUBLE_EQ(torsion.cor, 0.0);
  EXPECT_NEAR(torsion.viscousCoefficient, sigma10, 1e-15);
  double largest = 0.0;
  for (const ContactLoad load : {ContactLoad{fn, 0.3, 4e-3}, ContactLoad{fn, 1.0, 1e-3},
                                 ContactLoad{fn, 1.2, 1e-5}, ContactLoad{fn, 1.2, -1e-7}}) {
    const ContactLimitSurface ls = evaluateContact(curvesK4(), constant, load, 0.0);
    const ContactLimitSurface eq11 = evaluateContact(curvesK4(), equivalent, load, 0.0);
    EXPECT_NEAR(ls.viscousCoefficient, sigma10 * (1.0 + 2.0 * ls.cor * ls.cor),
                1e-12 * ls.viscousCoefficient);
    EXPECT_NEAR(ls.viscousCoefficient, eq11.viscousCoefficient, 1e-9 * eq11.viscousCoefficient);
    largest = std::max(largest, ls.viscousCoefficient);
  }
  // A load that is all force (the CoR at the clamp) is damped 2·10⁴ times more than a twist.
  EXPECT_GT(largest, 1e4 * sigma10);
}

}  // namespace
}  // namespace handover::core
