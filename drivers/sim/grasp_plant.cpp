// Implicit integration of the grasp plant: Newton on the object's velocity with all contacts.
#include "drivers/sim/grasp_plant.hpp"

#include <cmath>

namespace handover::drivers::sim {

double boxInertia(double mass, double a, double b) {
  return mass * (a * a + b * b) / 12.0;
}

double cylinderInertia(double mass, double diameter, double length) {
  const double r = 0.5 * diameter;
  return mass * (3.0 * r * r + length * length) / 12.0;
}

GraspPlant::GraspPlant(const RigidObject& object) : object_(object) {}

int GraspPlant::addGripper(const PadProperties& pad, double padStiffness) {
  GripperBody body{.pose = {},
                   .twist = {},
                   .fingerWidth = object_.width + 0.04,
                   .padStiffness = padStiffness,
                   .pads = {ContactPatch(pad), ContactPatch(pad)},
                   .normalForce = {0.0, 0.0},
                   .relativeTwist = {}};
  grippers_.push_back(std::move(body));
  return static_cast<int>(grippers_.size()) - 1;
}

int GraspPlant::addHand() {
  hands_.emplace_back();
  return static_cast<int>(hands_.size()) - 1;
}

Vector2 GraspPlant::toWorld(const Vector2& objectPoint) const {
  return pose_.position + rotation2(pose_.angle) * objectPoint;
}

Vector2 GraspPlant::toObject(const Vector2& worldPoint) const {
  return rotation2(pose_.angle).transpose() * (worldPoint - pose_.position);
}

double GraspPlant::gripperNormalForce(const GripperBody& gripper) const {
  // The fingers squeeze the object only where it is between them.
  const Vector2 local = toObject(gripper.pose.position);
  if (std::abs(local.x()) > object_.halfExtent.x() ||
      std::abs(local.y()) > object_.halfExtent.y()) {
    return 0.0;
  }
  const double compression = 0.5 * (object_.width - gripper.fingerWidth);  // per finger
  return compression > 0.0 ? gripper.padStiffness * compression : 0.0;
}

GraspPlant::Evaluation GraspPlant::evaluate(const Eigen::Vector3d& velocity, double h,
                                            bool commit) {
  Evaluation e;
  const Vector2 v(velocity.x(), velocity.y());
  const double omega = velocity.z();
  e.force.y() -= object_.mass * kGravity;

  for (GripperBody& gripper : grippers_) {
    const Eigen::Matrix2d r = rotation2(gripper.pose.angle);
    const Vector2 lever = gripper.pose.position - pose_.position;  // CoG → contact centre
    // Object surface velocity at the contact centre relative to the gripper, in the grasp frame.
    const Vector2 relativeWorld = v + omega * perpendicular(lever) - gripper.twist.linear;
    const Vector2 relative = r.transpose() * relativeWorld;
    const double relativeRate = omega - gripper.twist.angular;
    if (commit) gripper.relativeTwist = {relative, relativeRate};
    // ∂(relative, relativeRate)/∂(v, ω)
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    a.topLeftCorner<2, 2>() = r.transpose();
    a.block<2, 1>(0, 2) = r.transpose() * perpendicular(lever);
    a(2, 2) = 1.0;
    // (force, torsion) in the grasp frame → (force, torque about the CoG) in the plane
    Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
    b.topLeftCorner<2, 2>() = r;
    b.block<1, 2>(2, 0) = Eigen::RowVector2d(-lever.y(), lever.x()) * r;
    b(2, 2) = 1.0;
    for (int finger = 0; finger < 2; ++finger) {
      const double normal = gripperNormalForce(gripper);
      ContactPatch& pad = gripper.pads[finger];
      if (commit) {
        gripper.normalForce[finger] = normal;
        pad.commit(normal, relative, relativeRate, h);
        continue;
      }
      const ContactPatch::Response response = pad.respond(normal, relative, relativeRate, h);
      const Eigen::Vector3d local(response.onObject.force.x(), response.onObject.force.y(),
                                  response.onObject.torsion);
      e.force += b * local;
      e.jacobian += b * response.jacobian * a;
    }
  }

  for (HandGrasp& hand : hands_) {
    if (!hand.active) {
      if (commit) {
        hand.force.setZero();
        hand.torque = 0.0;
        hand.slipping = false;
      }
      continue;
    }
    const Vector2 arm = rotation2(pose_.angle) * hand.objectPoint;
    const Vector2 point = pose_.position + arm;
    const Vector2 pointVelocity = v + omega * perpendicular(arm);
    // Impedance of the hand toward its anchor, evaluated at the end of the step (implicit).
    Vector2 demand =
        hand.stiffness * (hand.anchor + h * hand.anchorVelocity - (point + h * pointVelocity)) +
        hand.damping * (hand.anchorVelocity - pointVelocity) + hand.feedforward;
    const double gain = hand.stiffness * h + hand.damping;
    double torqueDemand =
        hand.rotationalStiffness * (hand.anchorAngle - (pose_.angle + h * omega)) -
        hand.rotationalDamping * omega;
    const double torqueGain = hand.rotationalStiffness * h + hand.rotationalDamping;
    // Friction-limited grasp: the skin slips beyond μ·grip (force) and μ·grip·arm (torque).
    const double forceLimit = hand.friction * hand.gripForce;
    const double torqueLimit = forceLimit * hand.torqueArm;
    double forceScale = 1.0;
    double torqueScale = 1.0;
    if (demand.norm() > forceLimit) forceScale = forceLimit / std::max(demand.norm(), 1e-300);
    if (std::abs(torqueDemand) > torqueLimit) {
      torqueScale = torqueLimit / std::max(std::abs(torqueDemand), 1e-300);
    }
    demand *= forceScale;
    torqueDemand *= torqueScale;
    const double torque = cross2(arm, demand) + torqueDemand;
    if (commit) {
      hand.force = demand;
      hand.torque = torque;
      hand.slipping = forceScale < 1.0 || torqueScale < 1.0;
      // Elasto-plastic anchor: while slipping, the anchor follows so the spring stays at the
      // friction limit instead of winding up.
      if (forceScale < 1.0 && hand.stiffness > 0.0) {
        const Vector2 pointNext = point + h * pointVelocity;
        const Vector2 stretch = hand.anchor + h * hand.anchorVelocity - pointNext;
        hand.anchor = pointNext + forceScale * stretch - h * hand.anchorVelocity;
      }
      if (torqueScale < 1.0 && hand.rotationalStiffness > 0.0) {
        const double angleNext = pose_.angle + h * omega;
        hand.anchorAngle = angleNext + torqueScale * (hand.anchorAngle - angleNext);
      }
      continue;
    }
    e.force.x() += demand.x();
    e.force.y() += demand.y();
    e.force.z() += torque;
    // Jacobian (with the saturation factor frozen): ∂demand/∂(v, ω) = −gain·[I, ⊥arm].
    Eigen::Matrix<double, 2, 3> dPoint;
    dPoint << 1.0, 0.0, -arm.y(), 0.0, 1.0, arm.x();
    const Eigen::Matrix<double, 2, 3> dDemand = -forceScale * gain * dPoint;
    e.jacobian.topRows<2>() += dDemand;
    e.jacobian.row(2) += arm.x() * dDemand.row(1) - arm.y() * dDemand.row(0);
    e.jacobian(2, 2) -= torqueScale * torqueGain;
  }

  if (push_.force.squaredNorm() > 0.0) {
    const Vector2 arm = rotation2(pose_.angle) * push_.objectPoint;
    e.force.x() += push_.force.x();
    e.force.y() += push_.force.y();
    e.force.z() += cross2(arm, push_.force);
  }
  return e;
}

void GraspPlant::step(double h) {
  if (frozen_) {
    evaluate(Eigen::Vector3d::Zero(), h, true);  // sensors still see the contacts
    return;
  }
  const Eigen::Vector3d mass(object_.mass, object_.mass, object_.inertia);
  const Eigen::Vector3d previous(twist_.linear.x(), twist_.linear.y(), twist_.angular);
  Eigen::Vector3d velocity = previous;
  // Residual r(V) = M·(V − V₀)/h − F(V) = 0, Newton with the contacts' Jacobian.
  lastIterations_ = 0;
  for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
    const Evaluation e = evaluate(velocity, h, false);
    const Eigen::Vector3d residual = mass.cwiseProduct(velocity - previous) / h - e.force;
    Eigen::Matrix3d derivative = -e.jacobian;
    derivative.diagonal() += mass / h;
    const Eigen::Vector3d delta = derivative.partialPivLu().solve(residual);
    velocity -= delta;
    lastIterations_ = iteration + 1;
    if (std::abs(delta.x()) + std::abs(delta.y()) < 1e-12 && std::abs(delta.z()) < 1e-10) break;
  }
  evaluate(velocity, h, true);
  twist_.linear = velocity.head<2>();
  twist_.angular = velocity.z();
  pose_.position += h * twist_.linear;
  pose_.angle += h * twist_.angular;
}

double GraspPlant::mechanicalEnergy() const {
  double energy = 0.5 * object_.mass * twist_.linear.squaredNorm() +
                  0.5 * object_.inertia * twist_.angular * twist_.angular +
                  object_.mass * kGravity * pose_.position.y();
  for (const GripperBody& gripper : grippers_) {
    for (int finger = 0; finger < 2; ++finger) {
      energy += gripper.pads[finger].bristleEnergy(gripper.normalForce[finger]);
    }
  }
  return energy;
}

}  // namespace handover::drivers::sim
