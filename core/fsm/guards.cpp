// Guards of docs/method.md §5. Each first rejects non-finite arguments, then compares.
#include "core/fsm/guards.hpp"

#include <cmath>

namespace handover::core::fsm {
namespace {

bool allFinite(double a, double b) {
  return std::isfinite(a) && std::isfinite(b);
}

bool allFinite(double a, double b, double c) {
  return allFinite(a, b) && std::isfinite(c);
}

bool allFinite(double a, double b, double c, double d) {
  return allFinite(a, b, c) && std::isfinite(d);
}

}  // namespace

bool loadSharingStarted(double verticalForce, double initialVerticalForce, double shareRatio) {
  if (!allFinite(verticalForce, initialVerticalForce, shareRatio)) return false;
  return verticalForce > shareRatio * initialVerticalForce;  // Eq. 14
}

bool loadSharingWithdrawn(double verticalForce, double initialVerticalForce, double withdrawRatio) {
  if (!allFinite(verticalForce, initialVerticalForce, withdrawRatio)) return false;
  return verticalForce < withdrawRatio * initialVerticalForce;  // Eq. 15
}

bool releaseCueDetected(double verticalForce, double pullForce, double liftThreshold,
                        double pullThreshold) {
  if (!allFinite(verticalForce, pullForce, liftThreshold, pullThreshold)) return false;
  return verticalForce > liftThreshold || pullForce > pullThreshold;  // Eq. 16
}

bool partnerTakingAction(double verticalForce, double initialVerticalForce, double pullForce,
                         double shareRatio, double pullThreshold) {
  if (!allFinite(verticalForce, initialVerticalForce, pullForce) ||
      !allFinite(shareRatio, pullThreshold)) {
    return false;
  }
  return verticalForce > 0.5 * shareRatio * initialVerticalForce || pullForce > 0.5 * pullThreshold;
}

bool giverPullCueDetected(double pullForce, double pullThreshold) {
  if (!allFinite(pullForce, pullThreshold)) return false;
  return pullForce > pullThreshold;  // Eq. 17
}

bool virtualSlipExceeded(double virtualAngle, double virtualAngleThreshold) {
  if (!allFinite(virtualAngle, virtualAngleThreshold)) return false;
  return std::abs(virtualAngle) > virtualAngleThreshold;  // Eq. 18
}

bool giverLoadOutsideContractedLs(bool insideContractedLs, double gripForce, double minGripForce) {
  if (!allFinite(gripForce, minGripForce)) return false;
  return !insideContractedLs && gripForce > minGripForce;
}

bool receiverAbortCueDetected(double pullForce, double pullThreshold) {
  if (!allFinite(pullForce, pullThreshold)) return false;
  return pullForce < -pullThreshold;  // Eq. 19
}

bool fullLoadArrived(double pullForce, double slipVelocity, double pullThreshold,
                     double slipVelocityThreshold) {
  if (!allFinite(pullForce, slipVelocity, pullThreshold, slipVelocityThreshold)) return false;
  return pullForce >= -pullThreshold && std::abs(slipVelocity) > slipVelocityThreshold;  // Eq. 20
}

bool graspPoseReached(bool trajectoryEnded, double servoErrorNorm, double servoTolerance) {
  if (!allFinite(servoErrorNorm, servoTolerance)) return false;
  return trajectoryEnded && servoErrorNorm < servoTolerance;
}

bool graspContactEstablished(int contacts, double gripForce, double contactForce) {
  if (!allFinite(gripForce, contactForce)) return false;
  return contacts >= 2 && gripForce >= contactForce;
}

double graspContactForce(double contactForceRatio, double minGripForce) {
  return contactForceRatio * minGripForce;
}

bool gripReleased(double gripForce, double gripForceReference, double contactThreshold) {
  if (!allFinite(gripForce, gripForceReference, contactThreshold)) return false;
  return gripForce < contactThreshold || gripForceReference <= 0.0;
}

bool slipQuiet(double slipVelocity, double slipVelocityThreshold) {
  if (!allFinite(slipVelocity, slipVelocityThreshold)) return false;
  return std::abs(slipVelocity) < slipVelocityThreshold;
}

}  // namespace handover::core::fsm
