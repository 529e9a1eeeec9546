// Implicit integration of the grasp plant: Newton on the object's velocity with all contacts.
#include "drivers/sim/grasp_plant.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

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
                   .reference = {},
                   .referenceTwist = {},
                   .compliance = {.enabled = false},  // rigid until setCompliance()
                   .fingerWidth = object_.width + 0.04,
                   .padStiffness = padStiffness,
                   .pads = {ContactPatch(pad), ContactPatch(pad)},
                   .normalForce = {0.0, 0.0},
                   .relativeTwist = {}};
  grippers_.push_back(std::move(body));
  column_.push_back(-1);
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

void GraspPlant::setCompliance(int index, const ArmCompliance& compliance) {
  if (compliance.enabled) {
    int others = 0;
    for (int g = 0; g < gripperCount(); ++g) {
      if (g != index && grippers_[g].compliance.enabled) ++others;
    }
    if (others >= kMaxCompliantGrippers) {
      throw std::invalid_argument(
          "grasp plant: gripper " + std::to_string(index) + " would be compliant arm number " +
          std::to_string(others + 1) + "; the implicit step has unknowns for at most " +
          std::to_string(kMaxCompliantGrippers) + " (make the others rigid: arm.compliant false)");
    }
  }
  grippers_[index].compliance = compliance;
}

int GraspPlant::unknowns() const {
  int n = 3;
  for (int c : column_) n = std::max(n, c + 3);
  return n;
}

GraspPlant::GripperMotion GraspPlant::gripperMotion(std::size_t g,
                                                    const StateVector& velocity) const {
  const GripperBody& gripper = grippers_[g];
  const int column = column_[g];
  GripperMotion motion;
  // The gripper's twist: an unknown when its arm is compliant, the arm's command otherwise.
  motion.gripperTwist = gripper.referenceTwist;
  if (column >= 0) {
    motion.gripperTwist.linear = Vector2(velocity(column), velocity(column + 1));
    motion.gripperTwist.angular = velocity(column + 2);
  }
  const Eigen::Matrix2d r = rotation2(gripper.pose.angle);
  const Vector2 lever = gripper.pose.position - pose_.position;  // CoG → contact centre
  const Vector2 v(velocity(0), velocity(1));
  const double omega = velocity(2);
  // Object surface velocity at the contact centre relative to the gripper, in the grasp frame.
  const Vector2 relativeWorld = v + omega * perpendicular(lever) - motion.gripperTwist.linear;
  motion.relative = r.transpose() * relativeWorld;
  motion.relativeRate = omega - motion.gripperTwist.angular;
  return motion;
}

GraspPlant::HandResponse GraspPlant::handResponse(const HandGrasp& hand,
                                                  const StateVector& velocity, double h) const {
  HandResponse response;
  const Vector2 v(velocity(0), velocity(1));
  const double omega = velocity(2);
  response.arm = rotation2(pose_.angle) * hand.objectPoint;
  response.point = pose_.position + response.arm;
  response.pointVelocity = v + omega * perpendicular(response.arm);
  // Impedance of the hand toward its anchor, evaluated at the end of the step (implicit).
  Vector2 demand = hand.stiffness * (hand.anchor + h * hand.anchorVelocity -
                                     (response.point + h * response.pointVelocity)) +
                   hand.damping * (hand.anchorVelocity - response.pointVelocity) + hand.feedforward;
  response.gain = hand.stiffness * h + hand.damping;
  double torqueDemand = hand.rotationalStiffness * (hand.anchorAngle - (pose_.angle + h * omega)) -
                        hand.rotationalDamping * omega;
  response.torqueGain = hand.rotationalStiffness * h + hand.rotationalDamping;
  // Friction-limited grasp: the skin slips beyond μ·grip (force) and μ·grip·arm (torque).
  const double forceLimit = hand.friction * hand.gripForce;
  const double torqueLimit = forceLimit * hand.torqueArm;
  if (demand.norm() > forceLimit) {
    response.forceScale = forceLimit / std::max(demand.norm(), 1e-300);
  }
  if (std::abs(torqueDemand) > torqueLimit) {
    response.torqueScale = torqueLimit / std::max(std::abs(torqueDemand), 1e-300);
  }
  response.demand = demand * response.forceScale;
  response.torque = cross2(response.arm, response.demand) + torqueDemand * response.torqueScale;
  return response;
}

void GraspPlant::evaluate(const StateVector& velocity, double h, Evaluation& e) const {
  const int n = static_cast<int>(velocity.size());
  e.force.setZero(n);
  e.jacobian.setZero(n, n);
  e.force(1) -= object_.mass * kGravity;

  for (std::size_t g = 0; g < grippers_.size(); ++g) {
    const GripperBody& gripper = grippers_[g];
    const int column = column_[g];
    const GripperMotion motion = gripperMotion(g, velocity);
    const Eigen::Matrix2d r = rotation2(gripper.pose.angle);
    const Vector2 lever = gripper.pose.position - pose_.position;
    // ∂(relative, rate)/∂(gripper twist), and (force, torsion) in the grasp frame → on the
    // gripper (reversed, about its contact centre).
    Eigen::Matrix3d gripperMap = Eigen::Matrix3d::Zero();
    gripperMap.topLeftCorner<2, 2>() = -r.transpose();
    gripperMap(2, 2) = -1.0;
    Eigen::Matrix3d toGripper = Eigen::Matrix3d::Zero();
    toGripper.topLeftCorner<2, 2>() = -r;
    toGripper(2, 2) = -1.0;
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
    const double normal = gripperNormalForce(gripper);
    for (int finger = 0; finger < 2; ++finger) {
      const ContactPatch::Response response =
          gripper.pads[finger].respond(normal, motion.relative, motion.relativeRate, h);
      const Eigen::Vector3d local(response.onObject.force.x(), response.onObject.force.y(),
                                  response.onObject.torsion);
      e.force.head<3>() += b * local;
      e.jacobian.topLeftCorner<3, 3>() += b * response.jacobian * a;
      if (column >= 0) {
        e.force.segment<3>(column) += toGripper * local;
        e.jacobian.block<3, 3>(0, column) += b * response.jacobian * gripperMap;
        e.jacobian.block<3, 3>(column, 0) += toGripper * response.jacobian * a;
        e.jacobian.block<3, 3>(column, column) += toGripper * response.jacobian * gripperMap;
      }
    }
    if (column >= 0) {
      // The arm's impedance pulls the gripper toward the commanded pose (end of the step).
      const PlanarTwist& gripperTwist = motion.gripperTwist;
      const ArmCompliance& c = gripper.compliance;
      const double damping = 2.0 * c.dampingRatio * std::sqrt(c.stiffness * c.mass);
      const double rotationalDamping =
          2.0 * c.dampingRatio * std::sqrt(c.rotationalStiffness * c.inertia);
      const Vector2 stretch =
          gripper.reference.position - (gripper.pose.position + h * gripperTwist.linear);
      const Vector2 spring =
          c.stiffness * stretch + damping * (gripper.referenceTwist.linear - gripperTwist.linear);
      const double twist = std::remainder(
          gripper.reference.angle - (gripper.pose.angle + h * gripperTwist.angular), 2.0 * M_PI);
      e.force(column) += spring.x();
      e.force(column + 1) += spring.y();
      e.force(column + 2) +=
          c.rotationalStiffness * twist +
          rotationalDamping * (gripper.referenceTwist.angular - gripperTwist.angular);
      e.jacobian(column, column) -= c.stiffness * h + damping;
      e.jacobian(column + 1, column + 1) -= c.stiffness * h + damping;
      e.jacobian(column + 2, column + 2) -= c.rotationalStiffness * h + rotationalDamping;
    }
  }

  for (const HandGrasp& hand : hands_) {
    if (!hand.active) continue;
    const HandResponse response = handResponse(hand, velocity, h);
    e.force(0) += response.demand.x();
    e.force(1) += response.demand.y();
    e.force(2) += response.torque;
    // Jacobian (with the saturation factor frozen): ∂demand/∂(v, ω) = −gain·[I, ⊥arm].
    const Vector2& arm = response.arm;
    Eigen::Matrix<double, 2, 3> dPoint;
    dPoint << 1.0, 0.0, -arm.y(), 0.0, 1.0, arm.x();
    const Eigen::Matrix<double, 2, 3> dDemand = -response.forceScale * response.gain * dPoint;
    e.jacobian.block<2, 3>(0, 0) += dDemand;
    e.jacobian.block<1, 3>(2, 0) += arm.x() * dDemand.row(1) - arm.y() * dDemand.row(0);
    e.jacobian(2, 2) -= response.torqueScale * response.torqueGain;
  }

  if (push_.force.squaredNorm() > 0.0) {
    const Vector2 arm = rotation2(pose_.angle) * push_.objectPoint;
    e.force(0) += push_.force.x();
    e.force(1) += push_.force.y();
    e.force(2) += cross2(arm, push_.force);
  }
}

void GraspPlant::commit(const StateVector& velocity, double h) {
  for (std::size_t g = 0; g < grippers_.size(); ++g) {
    GripperBody& gripper = grippers_[g];
    const GripperMotion motion = gripperMotion(g, velocity);
    gripper.relativeTwist = {motion.relative, motion.relativeRate};
    gripper.twist = motion.gripperTwist;
    const double normal = gripperNormalForce(gripper);
    for (int finger = 0; finger < 2; ++finger) {
      gripper.normalForce[finger] = normal;
      gripper.pads[finger].commit(normal, motion.relative, motion.relativeRate, h);
    }
  }
  for (HandGrasp& hand : hands_) {
    if (!hand.active) {
      hand.force.setZero();
      hand.torque = 0.0;
      hand.slipping = false;
      continue;
    }
    const HandResponse response = handResponse(hand, velocity, h);
    hand.force = response.demand;
    hand.torque = response.torque;
    hand.slipping = response.forceScale < 1.0 || response.torqueScale < 1.0;
    // Elasto-plastic anchor: while slipping, the anchor follows so the spring stays at the
    // friction limit instead of winding up.
    const double omega = velocity(2);
    if (response.forceScale < 1.0 && hand.stiffness > 0.0) {
      const Vector2 pointNext = response.point + h * response.pointVelocity;
      const Vector2 stretch = hand.anchor + h * hand.anchorVelocity - pointNext;
      hand.anchor = pointNext + response.forceScale * stretch - h * hand.anchorVelocity;
    }
    if (response.torqueScale < 1.0 && hand.rotationalStiffness > 0.0) {
      const double angleNext = pose_.angle + h * omega;
      hand.anchorAngle = angleNext + response.torqueScale * (hand.anchorAngle - angleNext);
    }
  }
}

void GraspPlant::step(double h) {
  // Which grippers are bodies of their own this step (compliant arms), and where their
  // unknowns start; a rigid gripper is exactly where its arm puts it.
  int next = 3;
  for (std::size_t g = 0; g < grippers_.size(); ++g) {
    GripperBody& gripper = grippers_[g];
    const bool compliant = gripper.compliance.enabled && next < kMaxUnknowns;
    column_[g] = compliant ? next : -1;
    if (compliant) {
      next += 3;
    } else {
      gripper.pose = gripper.reference;
      gripper.twist = gripper.referenceTwist;
    }
  }
  const int n = next;
  StateVector mass(n);
  StateVector previous(n);
  mass.head<3>() << object_.mass, object_.mass, object_.inertia;
  previous.head<3>() << twist_.linear.x(), twist_.linear.y(), twist_.angular;
  for (std::size_t g = 0; g < grippers_.size(); ++g) {
    const int c = column_[g];
    if (c < 0) continue;
    const GripperBody& gripper = grippers_[g];
    mass.segment<3>(c) << gripper.compliance.mass, gripper.compliance.mass,
        gripper.compliance.inertia;
    previous.segment<3>(c) << gripper.twist.linear.x(), gripper.twist.linear.y(),
        gripper.twist.angular;
  }
  StateVector velocity = previous;
  // Residual r(V) = M·(V − V₀)/h − F(V) = 0, Newton with the contacts' Jacobian. A frozen
  // (dropped) object is held at rest: its rows become V = 0.
  lastIterations_ = 0;
  lastConverged_ = false;
  double lastLinearUpdate = 0.0;
  double lastAngularUpdate = 0.0;
  for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
    evaluate(velocity, h, evaluation_);
    StateVector residual = mass.cwiseProduct(velocity - previous) / h - evaluation_.force;
    StateMatrix derivative = -evaluation_.jacobian;
    derivative.diagonal() += mass / h;
    if (frozen_) {
      derivative.topRows(3).setZero();
      derivative.topLeftCorner(3, 3).setIdentity();
      residual.head<3>() = velocity.head<3>();
    }
    const StateVector delta = derivative.partialPivLu().solve(residual);
    velocity -= delta;
    lastIterations_ = iteration + 1;
    lastLinearUpdate = std::abs(delta(0)) + std::abs(delta(1));
    lastAngularUpdate = std::abs(delta(2));
    bool converged = lastLinearUpdate < 1e-12 && lastAngularUpdate < 1e-10;
    for (int c = 3; c < n; ++c) converged = converged && std::abs(delta(c)) < 1e-9;
    if (converged) {
      lastConverged_ = true;
      break;
    }
  }
  if (!lastConverged_) {
    ++unconvergedSteps_;
    // NaN-aware: a diverged step must not read as a small update.
    if (!(lastLinearUpdate <= largestUnconvergedLinear_))
      largestUnconvergedLinear_ = lastLinearUpdate;
    if (!(lastAngularUpdate <= largestUnconvergedAngular_)) {
      largestUnconvergedAngular_ = lastAngularUpdate;
    }
  }
  commit(velocity, h);
  twist_.linear = velocity.head<2>();
  twist_.angular = velocity(2);
  pose_.position += h * twist_.linear;
  pose_.angle += h * twist_.angular;
  for (std::size_t g = 0; g < grippers_.size(); ++g) {
    if (column_[g] < 0) continue;
    GripperBody& gripper = grippers_[g];
    gripper.pose.position += h * gripper.twist.linear;
    gripper.pose.angle += h * gripper.twist.angular;
  }
}

double GraspPlant::mechanicalEnergy() const {
  double energy = 0.5 * object_.mass * twist_.linear.squaredNorm() +
                  0.5 * object_.inertia * twist_.angular * twist_.angular +
                  object_.mass * kGravity * pose_.position.y();
  for (const GripperBody& gripper : grippers_) {
    for (int finger = 0; finger < 2; ++finger) {
      energy += gripper.pads[finger].bristleEnergy(gripper.normalForce[finger]);
    }
    if (gripper.compliance.enabled) {
      // A compliant gripper's kinetic energy and its arm spring's (to the commanded pose).
      const ArmCompliance& c = gripper.compliance;
      const double twist = std::remainder(gripper.reference.angle - gripper.pose.angle, 2.0 * M_PI);
      energy +=
          0.5 * c.mass * gripper.twist.linear.squaredNorm() +
          0.5 * c.inertia * gripper.twist.angular * gripper.twist.angular +
          0.5 * c.stiffness * (gripper.reference.position - gripper.pose.position).squaredNorm() +
          0.5 * c.rotationalStiffness * twist * twist;
    }
  }
  return energy;
}

}  // namespace handover::drivers::sim
