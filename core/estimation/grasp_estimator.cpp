// Per-tick grasp estimation: two contacts' limit surfaces, their combination and the observers.
#include "core/estimation/grasp_estimator.hpp"

#include <algorithm>
#include <cmath>

namespace handover::core {
namespace {

// y of finger 1 enters with a minus sign: its frame's z axis is opposite to finger 0's.
SlipObserverInput combineObserverInputs(const ContactLimitSurface& finger0,
                                        const ContactLimitSurface& finger1) {
  return {finger0.frictionTorqueBound + finger1.frictionTorqueBound,
          finger0.generalizedTorque - finger1.generalizedTorque,
          finger0.viscousCoefficient + finger1.viscousCoefficient};
}

}  // namespace

GraspEstimator::GraspEstimator(const LimitSurfaceCurves& curves,
                               GraspEstimatorParameters parameters)
    : curves_(&curves), parameters_(parameters) {
  setParameters(parameters);
}

void GraspEstimator::setParameters(const GraspEstimatorParameters& parameters) {
  parameters_ = parameters;
  observer_.setParameters(parameters.observer);
  virtualObserver_.setParameters(parameters.observer);
}

void GraspEstimator::reset() {
  observer_.reset();
  virtualObserver_.reset();
  estimate_ = GraspEstimate{};
  guardStarted_ = false;
}

const GraspEstimate& GraspEstimator::step(const Wrench& finger0, const Wrench& finger1,
                                          const Eigen::Matrix3d& worldFromGrasp, double period) {
  GraspEstimate& e = estimate_;
  const std::array<const Wrench*, 2> wrenches{&finger0, &finger1};
  ContactFriction virtualFriction = parameters_.friction;
  virtualFriction.mu *= parameters_.virtualFrictionScale;

  bool finite = true;
  e.gripForce = 0.0;
  e.tangentialForce = 0.0;
  e.minGripForce = 0.0;
  e.contacts = 0;
  e.insideLimitSurface = true;
  e.insideVirtualLimitSurface = true;
  for (int i = 0; i < 2; ++i) {
    FingerEstimate& finger = e.fingers[i];
    finger.load = contactLoadFromWrench(*wrenches[i]);
    finger.limitSurface =
        evaluateContact(*curves_, parameters_.friction, finger.load, finger.limitSurface.cor);
    finger.virtualLimitSurface =
        evaluateContact(*curves_, virtualFriction, finger.load, finger.virtualLimitSurface.cor);
    if (finger.limitSurface.status == ContactStatus::InvalidInput) {
      finite = false;
      continue;
    }
    if (finger.limitSurface.status == ContactStatus::NoContact) continue;
    ++e.contacts;
    e.gripForce += finger.load.normalForce;
    e.tangentialForce += finger.load.tangentialForce;
    e.minGripForce += finger.limitSurface.minGripForce;
    e.insideLimitSurface = e.insideLimitSurface && finger.limitSurface.inside;
    e.insideVirtualLimitSurface = e.insideVirtualLimitSurface && finger.virtualLimitSurface.inside;
  }
  e.minGripForce *= parameters_.staticMargin;
  e.freePivotForce = e.tangentialForce / parameters_.friction.mu;
  e.observerInput = combineObserverInputs(e.fingers[0].limitSurface, e.fingers[1].limitSurface);
  e.virtualObserverInput =
      combineObserverInputs(e.fingers[0].virtualLimitSurface, e.fingers[1].virtualLimitSurface);

  e.graspLoad = objectLoadInGraspFrame(finger0, finger1, parameters_.fingerOffset);
  e.world = worldLoad(e.graspLoad, worldFromGrasp);
  if (e.world.force.allFinite() && std::isfinite(e.world.verticalForce) &&
      std::isfinite(e.world.pullForce) && std::isfinite(period) && period > 0.0) {
    const double alpha = (parameters_.guardFilterTime > 0.0 && guardStarted_)
                             ? 1.0 - std::exp(-period / parameters_.guardFilterTime)
                             : 1.0;
    // Clamped to what a load can be: a sample of 1e300 N would otherwise take ≈ 690 time
    // constants (17 s) to leave the filter (the ports reject such a sample before).
    const auto bounded = [](double x) { return std::clamp(x, -kLargestLoad, kLargestLoad); };
    const Eigen::Vector3d force = e.world.force.cwiseMax(-kLargestLoad).cwiseMin(kLargestLoad);
    e.guardLoad.force += alpha * (force - e.guardLoad.force);
    e.guardLoad.verticalForce +=
        alpha * (bounded(e.world.verticalForce) - e.guardLoad.verticalForce);
    e.guardLoad.pullForce += alpha * (bounded(e.world.pullForce) - e.guardLoad.pullForce);
    e.guardLoad.pullDefined = e.world.pullDefined;
    guardStarted_ = true;
  }

  e.fault = EstimateFault::None;
  if (!finite) {
    // Invalid sample: keep the observers' state (a transient must not reset the slip history)
    // and report; the grip controller holds its reference on an invalid estimate.
    e.fault = EstimateFault::NonFiniteWrench;
    e.valid = false;
    return e;
  }
  const SlipObserverStatus real = observer_.step(e.observerInput, period);
  const SlipObserverStatus virt = virtualObserver_.step(e.virtualObserverInput, period);
  e.slipVelocity = observer_.slipVelocity();
  e.virtualSlipVelocity = virtualObserver_.slipVelocity();
  if (real != SlipObserverStatus::Ok || virt != SlipObserverStatus::Ok) {
    e.fault = EstimateFault::ObserverReset;
  }
  e.valid = e.fault == EstimateFault::None;
  return e;
}

}  // namespace handover::core
