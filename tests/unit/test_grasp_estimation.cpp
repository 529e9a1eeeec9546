// Two fingertip wrenches → contact loads, grasp-frame object load, world-frame f_z^w and f_pull,
// and the two-finger combination of the limit surfaces (docs/method.md §1 "Two fingers", §5).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/estimation/grasp_estimator.hpp"
#include "core/grasp/grasp_wrench.hpp"

namespace handover::core {
namespace {

constexpr double kOffset = 0.05;

const LimitSurfaceCurves& curves() {
  static const LimitSurfaceCurves table(4.0);
  return table;
}

GraspEstimatorParameters parametersA() {
  GraspEstimatorParameters p;
  p.friction = ContactFriction{0.85, 1.83e-3, 0.254, 3.47e8, 0.03};
  p.fingerOffset = kOffset;
  return p;
}

// Grasp frame in the world: grasp y (the direction the object leaves the gripper) horizontal
// along world x, grasp z (grasp axis) along world y, grasp x down.
Eigen::Matrix3d sideGrasp() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(0, 0, -1);
  r.col(1) = Eigen::Vector3d(1, 0, 0);
  r.col(2) = Eigen::Vector3d(0, 1, 0);
  return r;
}

// Fingertip loads of an object hanging in the side grasp with weight W: the object pulls each
// finger down (world −z = grasp +x). Finger 1's frame has its x reversed.
void hangingWeight(double weight, double squeeze, Wrench& f0, Wrench& f1) {
  f0.force = {0.5 * weight, 0.0, squeeze};
  f1.force = {-0.5 * weight, 0.0, squeeze};
  f0.torque.setZero();
  f1.torque.setZero();
}

TEST(GraspWrench, ContactLoadOfAFingertip) {
  Wrench w;
  w.force = {0.3, -0.4, 2.0};
  w.torque = {0.1, 0.2, -1e-3};
  const ContactLoad load = contactLoadFromWrench(w);
  EXPECT_DOUBLE_EQ(load.normalForce, 2.0);
  EXPECT_DOUBLE_EQ(load.tangentialForce, 0.5);
  EXPECT_DOUBLE_EQ(load.torsion, -1e-3);
}

TEST(GraspWrench, NormalForcesCancelAndTheWeightAppearsDownwardInTheWorld) {
  Wrench f0;
  Wrench f1;
  hangingWeight(2.84, 3.0, f0, f1);
  const Wrench load = objectLoadInGraspFrame(f0, f1, kOffset);
  EXPECT_NEAR(load.force.x(), 2.84, 1e-12);
  EXPECT_NEAR(load.force.z(), 0.0, 1e-12);
  EXPECT_NEAR(load.torque.norm(), 0.0, 1e-12);
  const WorldLoad world = worldLoad(load, sideGrasp());
  EXPECT_NEAR(world.verticalForce, -2.84, 1e-12);  // negative while holding the weight
  EXPECT_TRUE(world.pullDefined);
  EXPECT_NEAR(world.pullForce, 0.0, 1e-12);
}

TEST(GraspWrench, PullingTheObjectOutGivesAPositivePullForce) {
  Wrench f0;
  Wrench f1;
  hangingWeight(2.84, 3.0, f0, f1);
  f0.force.y() += 0.4;  // the partner drags the object along grasp +y: both fingers feel +y
  f1.force.y() += 0.4;
  const WorldLoad world = worldLoad(objectLoadInGraspFrame(f0, f1, kOffset), sideGrasp());
  EXPECT_NEAR(world.pullForce, 0.8, 1e-12);
  // Lifting: the partner carries part of the weight, f_z^w rises toward zero.
  hangingWeight(1.0, 3.0, f0, f1);
  EXPECT_NEAR(worldLoad(objectLoadInGraspFrame(f0, f1, kOffset), sideGrasp()).verticalForce, -1.0,
              1e-12);
}

TEST(GraspWrench, OpposedTangentialForcesMakeAMomentAboutTheGraspOrigin) {
  Wrench f0;
  Wrench f1;
  f0.force = {0.0, 1.0, 2.0};   // finger 0 at z = +d/2 pushed along +y
  f1.force = {0.0, -1.0, 2.0};  // finger 1 at z = −d/2 pushed along −y
  const Wrench load = objectLoadInGraspFrame(f0, f1, kOffset);
  EXPECT_NEAR(load.force.norm(), 0.0, 1e-12);
  // r × f: (0,0,d/2)×(0,1,0) + (0,0,−d/2)×(0,−1,0) = (−d/2,0,0)·2
  EXPECT_NEAR(load.torque.x(), -kOffset, 1e-12);
}

TEST(GraspWrench, PullIsUndefinedWhenTheGraspYAxisIsVertical) {
  Eigen::Matrix3d upright = Eigen::Matrix3d::Identity();
  upright.col(1) = Eigen::Vector3d(0, 0, 1);
  upright.col(2) = Eigen::Vector3d(0, -1, 0);
  Wrench load;
  load.force = {0.0, 1.0, 0.0};
  const WorldLoad world = worldLoad(load, upright);
  EXPECT_FALSE(world.pullDefined);
  EXPECT_DOUBLE_EQ(world.pullForce, 0.0);
  EXPECT_NEAR(world.verticalForce, 1.0, 1e-12);
}

TEST(GraspEstimator, SumsNormalForcesAndMinimumGripForcesWithTheMargin) {
  GraspEstimatorParameters p = parametersA();
  p.staticMargin = 1.1;
  GraspEstimator estimator(curves(), p);
  Wrench f0;
  Wrench f1;
  hangingWeight(2.84, 3.0, f0, f1);
  const GraspEstimate& e = estimator.step(f0, f1, sideGrasp(), 0.002);
  ASSERT_TRUE(e.valid);
  EXPECT_EQ(e.contacts, 2);
  EXPECT_DOUBLE_EQ(e.gripForce, 6.0);
  EXPECT_NEAR(e.tangentialForce, 2.84, 1e-12);
  // Pure translation: each finger needs (W/2)/μ, their sum W/μ, times m_s.
  EXPECT_NEAR(e.minGripForce, 1.1 * 2.84 / 0.85, 1e-3 * 3.7);
  EXPECT_NEAR(e.freePivotForce, 2.84 / 0.85, 1e-12);
  EXPECT_NEAR(e.world.verticalForce, -2.84, 1e-12);
  EXPECT_TRUE(e.insideLimitSurface);
}

TEST(GraspEstimator, TorsionOfBothFingersAddsInTheObserverInput) {
  GraspEstimator estimator(curves(), parametersA());
  Wrench f0;
  Wrench f1;
  hangingWeight(1.0, 2.0, f0, f1);
  f0.torque.z() = 2e-3;   // object turning about grasp +z: +τ in finger 0's frame,
  f1.torque.z() = -2e-3;  // −τ in finger 1's (its z axis is reversed)
  const GraspEstimate& e = estimator.step(f0, f1, sideGrasp(), 0.002);
  const double y0 = e.fingers[0].limitSurface.generalizedTorque;
  const double y1 = e.fingers[1].limitSurface.generalizedTorque;
  EXPECT_NEAR(y0, -y1, 1e-15);
  EXPECT_NEAR(e.observerInput.generalizedTorque, 2.0 * y0, 1e-15);
  EXPECT_NEAR(
      e.observerInput.frictionTorqueBound,
      e.fingers[0].limitSurface.frictionTorqueBound + e.fingers[1].limitSurface.frictionTorqueBound,
      1e-15);
  // The virtual LS (κμ) is smaller: more grip needed for the same load.
  EXPECT_GT(e.fingers[0].virtualLimitSurface.minGripForce, e.fingers[0].limitSurface.minGripForce);
  EXPECT_LT(e.virtualObserverInput.frictionTorqueBound, e.observerInput.frictionTorqueBound);
}

TEST(GraspEstimator, VirtualObserverPredictsSlipBeforeTheRealOne) {
  GraspEstimator estimator(curves(), parametersA());
  Wrench f0;
  Wrench f1;
  // A torsional load that 2 N of grip holds with μ but not with 0.9·μ.
  const double tauLimit = 0.85 * curves().xi() * 1.83e-3 * std::pow(1.0, 1.254);
  double realPeak = 0.0;
  double virtualPeak = 0.0;
  for (int i = 0; i < 500; ++i) {
    hangingWeight(0.05, 1.0, f0, f1);
    f0.torque.z() = 0.95 * tauLimit;
    f1.torque.z() = -0.95 * tauLimit;
    const GraspEstimate& e = estimator.step(f0, f1, sideGrasp(), 0.002);
    realPeak = std::max(realPeak, std::abs(e.slipVelocity));
    virtualPeak = std::max(virtualPeak, std::abs(e.virtualSlipVelocity));
  }
  EXPECT_LT(realPeak, 1e-4);
  EXPECT_GT(virtualPeak, 5e-3);
  EXPECT_GT(virtualPeak, 20.0 * realPeak);
}

TEST(GraspEstimator, OneFingerOffAndNonFiniteSamples) {
  GraspEstimator estimator(curves(), parametersA());
  Wrench f0;
  Wrench f1;
  hangingWeight(1.0, 2.0, f0, f1);
  f1.force.z() = 0.0;  // finger 1 lost contact
  const GraspEstimate& single = estimator.step(f0, f1, sideGrasp(), 0.002);
  EXPECT_TRUE(single.valid);
  EXPECT_EQ(single.contacts, 1);
  EXPECT_DOUBLE_EQ(single.gripForce, 2.0);
  EXPECT_EQ(single.fingers[1].limitSurface.status, ContactStatus::NoContact);

  f1.force.z() = std::numeric_limits<double>::quiet_NaN();
  const GraspEstimate& bad = estimator.step(f0, f1, sideGrasp(), 0.002);
  EXPECT_FALSE(bad.valid);
  EXPECT_EQ(bad.fault, EstimateFault::NonFiniteWrench);
}

}  // namespace
}  // namespace handover::core
