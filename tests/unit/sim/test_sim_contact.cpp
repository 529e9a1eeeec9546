// The simulated soft contact's emergent limit surface: slow rotations about different centres
// of rotation, imposed on the distributed LuGre patch until every element slides, give friction
// loads on SPEC §1's curves (k = 4) within 3%.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/limit_surface.hpp"
#include "drivers/sim/contact_patch.hpp"

namespace handover::drivers::sim {
namespace {

struct Sweep {
  double force;   // f̃ = |f_t| / (μ·f_n)
  double torque;  // τ̃ = |τ| / (μ·ξ·ρ·f_n)
};

// Rotate the pad about a CoR at c̃·ρ along x at `rate` for `seconds`, then read the load.
Sweep sweepAbout(ContactPatch& patch, double normalForce, double cor, double rate, double seconds) {
  patch.resetBristles();
  const double rho = patch.contactRadius(normalForce);
  const Vector2 centre(cor * rho, 0.0);
  const Vector2 velocity = -rate * Vector2(-centre.y(), centre.x());  // −ω·⊥(C): about C
  const double h = 1e-3;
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
  // SPEC §1 check values directly.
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

TEST(SimContact, ViscousFrictionMatchesBetaA) {
  PadProperties pad;  // β_a = 3.47e8
  ContactPatch patch(pad);
  const double fn = 2.0;
  const double rho = patch.contactRadius(fn);
  // In steady sliding at speed v the viscous part adds β_a·π·ρ²·v (translation) and
  // β_a·(π·ρ⁴/2)·ω (rotation about the centre); compare with and without viscosity.
  PadProperties dry = pad;
  dry.viscousPerArea = 0.0;
  ContactPatch dryPatch(dry);
  const double v = 2e-4;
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

}  // namespace
}  // namespace handover::drivers::sim
