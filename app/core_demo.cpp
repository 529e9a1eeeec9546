// The core demonstration printed by `handover-studio --demo`.
#include "app/core_demo.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/estimation/grasp_estimator.hpp"

namespace handover::app {
namespace {

constexpr double kGravity = 9.81;
constexpr double kFingerOffset = 0.05;

// The fingertip wrenches of a parallel grasp that carries `weight` (N) hanging `lever` (m) off
// the grasp axis, in equal halves: the object load on each finger, in its own frame.
void weightOnFingers(double weight, double lever, double squeeze, core::Wrench& finger0,
                     core::Wrench& finger1) {
  // Grasp frame: x horizontal, y up (object hangs below: its weight pulls along −y), z grasp axis.
  const double shear = -0.5 * weight;            // y component of the load on each finger
  const double torsion = -0.5 * weight * lever;  // about grasp z
  finger0.force = {0.0, shear, 0.5 * squeeze};
  finger0.torque = {0.0, 0.0, torsion};
  // Finger 1's frame is diag(−1, 1, −1) of the grasp frame: y unchanged, z (and τ_z) reversed.
  finger1.force = {0.0, shear, 0.5 * squeeze};
  finger1.torque = {0.0, 0.0, -torsion};
}

}  // namespace

void printCoreDemo(std::ostream& out, const ObjectDatabase& objects,
                   const core::ControlParameters& parameters) {
  const core::LimitSurfaceCurves curves(parameters.pressureExponent);
  char line[256];
  std::snprintf(line, sizeof line,
                "Handover Studio core demonstration: minimum grip force f_nLS (sum of both fingers,"
                " N)\nlimit surface k = %.3g, xi = %.4f, gamma = %.3f, margin m_s = %.2f\n\n",
                parameters.pressureExponent, curves.xi(), parameters.radiusExponent,
                parameters.staticMargin);
  out << line;
  out << "object  robot   mu    mass   load  lever   f_t(N)  f_nLS(N)  f_t/mu(N)  CoR c~\n";
  double lightest = std::numeric_limits<double>::infinity();
  for (const ObjectSpec& object : objects.objects()) {
    lightest = std::min(lightest, object.mass * kGravity);
    for (const ObjectFriction& friction : object.friction) {
      for (const double share : {0.5, 1.0}) {
        for (const double lever : {0.0, 0.01, 0.025}) {
          core::GraspEstimator estimator(
              curves, core::graspEstimatorParameters(parameters, friction.mu, friction.delta,
                                                     friction.viscousPerArea, friction.sigma1,
                                                     kFingerOffset));
          core::Wrench finger0;
          core::Wrench finger1;
          const double weight = share * object.mass * kGravity;
          weightOnFingers(weight, lever, 10.0, finger0, finger1);
          const core::GraspEstimate& e =
              estimator.step(finger0, finger1, Eigen::Matrix3d::Identity(), 0.002);
          std::snprintf(line, sizeof line,
                        "%-7s %-6s %5.2f %6.3f %5.0f%% %5.3f  %7.3f  %8.3f  %9.3f  %6.2f\n",
                        object.id.c_str(), friction.robot.c_str(), friction.mu, object.mass,
                        100.0 * share, lever, e.tangentialForce, e.minGripForce, e.freePivotForce,
                        e.fingers[0].limitSurface.cor);
          out << line;
        }
      }
    }
  }
  const double hysteresis = core::sharingHysteresis(parameters, lightest);
  std::snprintf(line, sizeof line,
                "\nR2H hysteresis (nu_w - nu_s)*|f_z,i| for the lightest object (%.3f N): %.3f N"
                " %s the force noise %.2f N (docs/method.md §6)\n",
                lightest, hysteresis,
                hysteresis > parameters.forceNoise ? "exceeds" : "DOES NOT exceed",
                parameters.forceNoise);
  out << line;
}

}  // namespace handover::app
