// The simulated soft contact's emergent limit surface: slow rotations about different centres
// of rotation, imposed on the distributed LuGre patch until every element slides, give friction
// loads on docs/method.md §1's curves (k = 4) within 3%; and the plant's own, velocity-saturating
// viscous law against docs/method.md §9.2's three conditions; the element loop's two-at-a-time path
// against the one-at-a-time one.
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact/limit_surface.hpp"
#include "drivers/sim/contact_patch.hpp"

namespace handover::drivers::sim {
namespace {

struct Sweep {
  double force;   // f̃ = |f_t| / (μ·f_n)
  double torque;  // τ̃ = |τ| / (μ·ξ·ρ·f_n)
};

// Rotate the pad about a CoR at c̃·ρ along x at `rate` for `seconds`, then read the load.
Sweep sweepAbout(ContactPatch& patch, double normalForce, double cor, double rate, double seconds,
                 double h = 1e-3) {
  patch.resetBristles();
  const double rho = patch.contactRadius(normalForce);
  const Vector2 centre(cor * rho, 0.0);
  const Vector2 velocity = -rate * Vector2(-centre.y(), centre.x());  // −ω·⊥(C): about C
  for (int i = 0; i < static_cast<int>(seconds / h); ++i)
    patch.commit(normalForce, velocity, rate, h);
  const double mu = patch.properties().friction;
  const double xi = core::pressureConstants(patch.properties().pressureExponent).xi;
  return {patch.fingertipLoad().force.norm() / (mu * normalForce),
          std::abs(patch.fingertipLoad().torsion) / (mu * xi * rho * normalForce)};
}

TEST(SimContact, EmergentLimitSurfaceMatchesSpecCurvesWithinThreePercent) {
  PadProperties pad;         // k = 4, 8 rings × 16 sectors: what the scenarios use
  pad.viscousPerArea = 0.0;  // the viscous part adds to, and is not part of, the LS
  ContactPatch patch(pad);
  const core::LimitSurfaceCurves reference(4.0);
  for (const double fn : {1.0, 6.0}) {
    for (const double cor : {0.0, 0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 5.0, 20.0}) {
      const Sweep s = sweepAbout(patch, fn, cor, 0.5, 4.0);  // 2 rad: every element slides
      const double expectedForce = std::abs(reference.normalisedForce(cor));
      const double expectedTorque = reference.normalisedTorque(cor);
      // 3% of the curve's scale (relative where the value is large, absolute near zero).
      EXPECT_NEAR(s.force, expectedForce, 0.03 * std::max(expectedForce, 0.1))
          << "f~ at c~=" << cor << " fn=" << fn;
      EXPECT_NEAR(s.torque, expectedTorque, 0.03 * std::max(expectedTorque, 0.1))
          << "tau~ at c~=" << cor << " fn=" << fn;
    }
  }
  // docs/method.md §1 check values directly.
  const Sweep quarter = sweepAbout(patch, 2.0, 0.25, 0.5, 4.0);
  EXPECT_NEAR(quarter.force, 0.263, 0.03 * 0.263);
  EXPECT_NEAR(quarter.torque, 0.949, 0.03 * 0.949);
  const Sweep two = sweepAbout(patch, 2.0, 2.0, 0.5, 4.0);
  EXPECT_NEAR(two.force, 0.971, 0.03 * 0.971);
  EXPECT_NEAR(two.torque, 0.184, 0.03 * 0.184);
}

TEST(SimContact, SteadySlidingEqualsTheCoulombSweepAndRadiusFollowsTheForceLaw) {
  PadProperties pad;
  pad.viscousPerArea = 0.0;
  ContactPatch patch(pad);
  const double fn = 3.0;
  const Sweep s = sweepAbout(patch, fn, 0.8, 0.5, 4.0);
  const double rho = patch.contactRadius(fn);
  EXPECT_NEAR(rho, 1.83e-3 * std::pow(fn, 0.254), 1e-15);
  const Vector2 centre(0.8 * rho, 0.0);
  const PadLoad coulomb = patch.coulombLoad(fn, -Vector2(-centre.y(), centre.x()), 1.0);
  const double xi = core::pressureConstants(4.0).xi;
  // After 2 rad only the elements right at the CoR are not yet fully sliding.
  EXPECT_NEAR(s.force, coulomb.force.norm() / (0.85 * fn), 3e-3);
  EXPECT_NEAR(s.torque, std::abs(coulomb.torsion) / (0.85 * xi * rho * fn), 3e-3);
}

TEST(SimContact, ViscousFrictionMatchesBetaAAtSlowSlip) {
  PadProperties pad;  // β_a = 3.47e8
  ContactPatch patch(pad);
  const double fn = 2.0;
  const double rho = patch.contactRadius(fn);
  // In steady slow sliding at speed v the viscous part adds β_a·π·ρ²·v (translation) and
  // β_a·(π·ρ⁴/2)·ω (rotation about the centre); compare with and without viscosity. (At 20 µm/s
  // the viscous stress is 5 % of where it saturates: tanh is linear there within 0.1 %.)
  PadProperties dry = pad;
  dry.viscousPerArea = 0.0;
  ContactPatch dryPatch(dry);
  const double v = 2e-5;
  for (int i = 0; i < 4000; ++i) {
    patch.commit(fn, Vector2(v, 0.0), 0.0, 1e-3);
    dryPatch.commit(fn, Vector2(v, 0.0), 0.0, 1e-3);
  }
  const double viscous = patch.fingertipLoad().force.x() - dryPatch.fingertipLoad().force.x();
  const double area = M_PI * rho * rho;
  EXPECT_NEAR(viscous, 3.47e8 * area * v, 0.02 * 3.47e8 * area * v);  // discretised disc area
}

TEST(SimContact, TrueMinimumNormalForceBracketsTheLimit) {
  ContactPatch patch;
  PadLoad load;
  load.force = Vector2(0.0, 1.2);
  load.torsion = 4e-4;
  const double minimum = patch.minimumNormalForce(load);
  EXPECT_TRUE(patch.holds(1.01 * minimum, load));
  EXPECT_FALSE(patch.holds(0.97 * minimum, load));
  PadLoad pureForce;
  pureForce.force = Vector2(1.7, 0.0);
  EXPECT_NEAR(patch.minimumNormalForce(pureForce), 1.7 / 0.85, 0.01 * 2.0);
}

// The plant's pad for the SIA5F fingertips on box C (objects.json: μ 0.65, δ 4.8 mm, σ1 0.02
// per fingertip): β_a for which Eq. 11 gives σ1 at the scenario's 11 N grip (5.5 N per finger).
PadProperties sia5fOnBoxC() {
  PadProperties pad;
  pad.friction = 0.65;
  pad.radiusScale = 4.8e-3;
  const double rho = pad.radiusScale * std::pow(5.5, pad.radiusExponent);
  pad.viscousPerArea = 0.02 / (0.5 * M_PI * std::pow(rho, 4.0));
  pad.viscousSaturation = 1.2;  // as r2r_object_C.json
  return pad;
}
PadProperties iiwaOnBoxC() {
  PadProperties pad;
  pad.friction = 0.57;
  pad.viscousPerArea = 2.61e8;
  pad.viscousSaturation = 1.2;
  return pad;
}

// The viscous (velocity-dependent) load of steady motion: wet minus dry patch, same motion.
PadLoad viscousLoad(const PadProperties& pad, double fn, const Vector2& velocity, double rate,
                    double seconds) {
  PadProperties dry = pad;
  dry.viscousPerArea = 0.0;
  ContactPatch wet(pad);
  ContactPatch dryPatch(dry);
  const double h = 1e-3;
  for (int i = 0; i < static_cast<int>(seconds / h); ++i) {
    wet.commit(fn, velocity, rate, h);
    dryPatch.commit(fn, velocity, rate, h);
  }
  PadLoad load;
  load.force = wet.fingertipLoad().force - dryPatch.fingertipLoad().force;
  load.torsion = wet.fingertipLoad().torsion - dryPatch.fingertipLoad().torsion;
  return load;
}

// docs/method.md §9.2 (a): at |ω| ≤ 0.1 rad/s the plant's rotational damping (viscous torsion / ω,
// about the contact centre) is within 20 % of the σ1 the observer uses for that pad: the constant
// 0.02 for the SIA5F, Eq. 11 (β_a·π·ρ⁴/2 at c̃ = 0) for the iiwa, at the grips these pads hold with.
TEST(SimContact, RotationalDampingAtSlowSlipIsTheObserversSigma1) {
  struct Case {
    const char* name;
    PadProperties pad;
    double fn;      // per finger
    double sigma1;  // what the observer uses, per fingertip
  };
  const PadProperties iiwa = iiwaOnBoxC();
  const auto eq11 = [&](double fn) {
    const double rho = iiwa.radiusScale * std::pow(fn, iiwa.radiusExponent);
    return 0.5 * M_PI * std::pow(rho, 4.0) * iiwa.viscousPerArea;
  };
  const Case cases[] = {{"SIA5F on C, 11 N", sia5fOnBoxC(), 5.5, 0.02},
                        {"iiwa on C, 12.5 N", iiwa, 6.25, eq11(6.25)},
                        {"iiwa on C, 3 N", iiwa, 1.5, eq11(1.5)}};
  for (const Case& c : cases) {
    for (const double rate : {0.01, 0.05, 0.1}) {
      const PadLoad load = viscousLoad(c.pad, c.fn, Vector2::Zero(), rate, 3.0);
      const double damping = std::abs(load.torsion) / rate;
      EXPECT_NEAR(damping, c.sigma1, 0.2 * c.sigma1) << c.name << " at " << rate << " rad/s";
    }
  }
}

// docs/method.md §9.2 (b): sliding at 1 N grip (0.5 N per finger) and 6 mm/s — the R2R receiver's
// regrasp — needs at most 2.5·μ·f_n (Coulomb and viscous together), on both pads. With the linear
// law the iiwa's β_a would need about 20 times its Coulomb force.
TEST(SimContact, SlidingAtTheRegraspSpeedNeedsAFewTimesTheCoulombForce) {
  for (const PadProperties& pad : {iiwaOnBoxC(), sia5fOnBoxC()}) {
    ContactPatch patch(pad);
    const double fn = 0.5;
    for (int i = 0; i < 2000; ++i) patch.commit(fn, Vector2(6e-3, 0.0), 0.0, 1e-3);
    const double drag = patch.fingertipLoad().force.norm();
    EXPECT_LE(drag, 2.5 * pad.friction * fn) << "mu " << pad.friction;
    EXPECT_GT(drag, pad.friction * fn);  // and more than Coulomb alone: it is still viscous
    PadProperties linear = pad;
    linear.viscousSaturation = 0.0;
    ContactPatch linearPatch(linear);
    for (int i = 0; i < 2000; ++i) linearPatch.commit(fn, Vector2(6e-3, 0.0), 0.0, 1e-3);
    EXPECT_GT(linearPatch.fingertipLoad().force.norm(), drag);
  }
}

// docs/method.md §9.2 (c): with the saturating viscous law on, the limit surface that emerges from
// slow rotations stays within 3 % of docs/method.md §1's curves, for both R2R pads. "Slow": no
// element moves faster than 1 µm/s (the iiwa's β_a·A is ≈ 5 N per mm/s of a 3 N contact), 2 rad in
// 20 000 implicit bristle steps.
TEST(SimContact, EmergentLimitSurfaceWithTheViscousLawStaysWithinThreePercent) {
  const core::LimitSurfaceCurves reference(4.0);
  for (const PadProperties& pad : {iiwaOnBoxC(), sia5fOnBoxC()}) {
    ContactPatch patch(pad);
    const double fn = 3.0;
    for (const double cor : {0.0, 0.25, 1.0, 2.0, 5.0, 20.0}) {
      const double rate = 1e-6 / ((cor + 1.0) * patch.contactRadius(fn));
      const Sweep s = sweepAbout(patch, fn, cor, rate, 2.0 / rate, 1e-4 / rate);
      const double expectedForce = std::abs(reference.normalisedForce(cor));
      const double expectedTorque = reference.normalisedTorque(cor);
      EXPECT_NEAR(s.force, expectedForce, 0.03 * std::max(expectedForce, 0.1))
          << "f~ at c~=" << cor << " mu " << pad.friction;
      EXPECT_NEAR(s.torque, expectedTorque, 0.03 * std::max(expectedTorque, 0.1))
          << "tau~ at c~=" << cor << " mu " << pad.friction;
    }
  }
}

// The plant's Newton step linearises the contact with the bristles' divisor and the viscous
// secant frozen: at slow slip that is the exact derivative of the load (central differences).
TEST(SimContact, ResponseJacobianIsTheDerivativeAtSlowSlip) {
  PadProperties pad = iiwaOnBoxC();
  pad.bristleStiffnessPerArea = 1.0;  // the bristles' frozen divisor is not part of this check
  const ContactPatch patch(pad);
  const double fn = 0.5;
  const Vector2 v = 1e-5 * Vector2(4e-3, -2e-3);
  const double w = 1e-5 * 0.3;
  const ContactPatch::Response base = patch.respond(fn, v, w, 1e-3);
  for (int k = 0; k < 3; ++k) {
    const double step = k < 2 ? 1e-9 : 3e-7;
    Vector2 vp = v, vm = v;
    double wp = w, wm = w;
    if (k < 2) {
      vp[k] += step;
      vm[k] -= step;
    } else {
      wp += step;
      wm -= step;
    }
    const ContactPatch::Response plus = patch.respond(fn, vp, wp, 1e-3);
    const ContactPatch::Response minus = patch.respond(fn, vm, wm, 1e-3);
    const Eigen::Vector3d numeric =
        (Eigen::Vector3d(plus.onObject.force.x(), plus.onObject.force.y(), plus.onObject.torsion) -
         Eigen::Vector3d(minus.onObject.force.x(), minus.onObject.force.y(),
                         minus.onObject.torsion)) /
        (2.0 * step);
    for (int r = 0; r < 3; ++r) {
      const double size = base.jacobian.row(r).cwiseAbs().maxCoeff();
      EXPECT_NEAR(base.jacobian(r, k), numeric[r], 1e-3 * size) << "row " << r << " column " << k;
    }
  }
}

// The element loop runs two elements at a time (SSE2) with the linear viscous law and one at a
// time otherwise. A saturation so high that tanh(x)/x is 1 to the last bit takes the one-at-a-time
// path with the same physics: both must give the same load and Jacobian, for an even and an odd
// element count (the odd one ends in a single element), with bristles already loaded, and
// commit() must leave on the finger the reaction of what respond() put on the object.
TEST(SimContact, ElementPairsAndSingleElementsGiveTheSameLoad) {
  for (const auto& [rings, sectors] : {std::pair{8, 16}, std::pair{3, 5}}) {
    PadProperties linear;
    linear.rings = rings;
    linear.sectors = sectors;
    PadProperties nearlyLinear = linear;
    nearlyLinear.viscousSaturation = 1e30;
    ContactPatch pairs(linear), singles(nearlyLinear);
    const double fn = 2.5, h = 1e-3;
    // Load the bristles (part sliding) the same way on both.
    for (int i = 0; i < 200; ++i) {
      pairs.commit(fn, Vector2(3e-3, -1e-3), 0.4, h);
      singles.commit(fn, Vector2(3e-3, -1e-3), 0.4, h);
    }
    const Vector2 v(-2e-3, 4e-3);
    const double w = -0.7;
    const ContactPatch::Response a = pairs.respond(fn, v, w, h);
    const ContactPatch::Response b = singles.respond(fn, v, w, h);
    const double scale = a.onObject.force.norm() + a.onObject.torsion / pairs.contactRadius(fn);
    ASSERT_GT(scale, 0.01) << rings << "x" << sectors;
    EXPECT_NEAR(a.onObject.force.x(), b.onObject.force.x(), 1e-12 * scale);
    EXPECT_NEAR(a.onObject.force.y(), b.onObject.force.y(), 1e-12 * scale);
    EXPECT_NEAR(a.onObject.torsion, b.onObject.torsion, 1e-12 * scale);
    const double jacobianScale = a.jacobian.cwiseAbs().maxCoeff();
    EXPECT_LT((a.jacobian - b.jacobian).cwiseAbs().maxCoeff(), 1e-12 * jacobianScale);
    EXPECT_EQ(a.jacobian(0, 1), 0.0);
    EXPECT_NEAR(a.jacobian(0, 2), a.jacobian(2, 0), 1e-15 * jacobianScale);  // symmetric
    pairs.commit(fn, v, w, h);
    EXPECT_NEAR(pairs.fingertipLoad().force.x(), -a.onObject.force.x(), 1e-12 * scale);
    EXPECT_NEAR(pairs.fingertipLoad().force.y(), -a.onObject.force.y(), 1e-12 * scale);
    EXPECT_NEAR(pairs.fingertipLoad().torsion, -a.onObject.torsion, 1e-12 * scale);
  }
}

}  // namespace
}  // namespace handover::drivers::sim
