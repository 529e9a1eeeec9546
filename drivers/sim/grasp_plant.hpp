// The physical grasp plant of the simulated world: one rigid object moving in the plane, held by
// any number of parallel grippers (two distributed soft contacts each) and human hands (compliant,
// friction-limited grasps), under gravity, the grippers' motion and external pushes. Implicit
// Euler with a Newton solve per step, so the stiff bristles and the large viscous friction are
// stable at millisecond steps. Independent of the controller's models.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "drivers/sim/contact_patch.hpp"
#include "drivers/sim/planar.hpp"

namespace handover::drivers::sim {

struct RigidObject {
  double mass = 0.29;             // kg
  double inertia = 1e-3;          // kg·m², about the CoG and the plane normal
  double width = 0.065;           // m, extent along the grasp axis (what the fingers squeeze)
  Vector2 halfExtent{0.03, 0.1};  // m, half sizes in the plane (object frame), for contact reach
};

// Moment of inertia of a box (in-plane sizes a, b) or of a cylinder whose axis lies in the
// plane (diameter d, length l), about the plane normal through the CoG.
double boxInertia(double mass, double a, double b);
double cylinderInertia(double mass, double diameter, double length);

// How an arm holds its gripper: a Cartesian impedance to the arm's commanded pose (robot arms in
// contact are compliant: two position-controlled grippers on one rigid object would otherwise
// squeeze it with unbounded internal forces).
struct ArmCompliance {
  bool enabled = true;
  double stiffness = 3000.0;          // N/m
  double rotationalStiffness = 30.0;  // N·m/rad
  double dampingRatio = 0.7;
  double mass = 1.0;      // kg, effective end-effector mass
  double inertia = 0.01;  // kg·m², effective about the plane normal
};

struct GripperBody {
  PlanarPose pose;             // grasp frame (contact centre) in the plane: where it is
  PlanarTwist twist;           // its velocity
  PlanarPose reference;        // where the arm commands it (end of the step)
  PlanarTwist referenceTwist;  // and how fast
  ArmCompliance compliance;
  double fingerWidth = 0.11;     // m, opening between the fingertip surfaces
  double padStiffness = 4000.0;  // N/m, normal compliance of one fingertip pad
  std::array<ContactPatch, 2> pads;
  std::array<double, 2> normalForce{0.0, 0.0};  // N per finger (output)
  PlanarTwist relativeTwist;  // object w.r.t. the gripper at the contact centre, grasp frame
};

struct HandGrasp {
  bool active = false;
  Vector2 objectPoint = Vector2::Zero();  // where the hand holds the object (object frame)
  Vector2 anchor = Vector2::Zero();       // hand target position (plane)
  Vector2 anchorVelocity = Vector2::Zero();
  double anchorAngle = 0.0;               // hand target orientation of the object (rad)
  double stiffness = 300.0;               // N/m
  double damping = 8.0;                   // N·s/m
  double rotationalStiffness = 3.0;       // N·m/rad: a hand holds an object's orientation firmly
  double rotationalDamping = 0.05;        // N·m·s/rad
  Vector2 feedforward = Vector2::Zero();  // N, force the hand applies on purpose (lift, pull)
  double gripForce = 10.0;                // N, the hand's squeeze
  double friction = 1.0;                  // μ of skin on the object
  double torqueArm = 0.02;                // m: torque capacity = μ·grip·arm
  Vector2 force = Vector2::Zero();        // output: force on the object (N)
  double torque = 0.0;                    // output (N·m)
  bool slipping = false;                  // output: the hand's grasp is at its friction limit
};

struct ExternalPush {
  Vector2 force = Vector2::Zero();        // N on the object
  Vector2 objectPoint = Vector2::Zero();  // application point (object frame)
};

class GraspPlant {
 public:
  static constexpr int kMaxNewtonIterations = 12;

  explicit GraspPlant(const RigidObject& object);

  const RigidObject& object() const { return object_; }
  // Object pose: CoG position and orientation; twist of the CoG.
  PlanarPose& objectPose() { return pose_; }
  const PlanarPose& objectPose() const { return pose_; }
  PlanarTwist& objectTwist() { return twist_; }
  const PlanarTwist& objectTwist() const { return twist_; }

  // A gripper on a rigid arm (setCompliance() makes it a body of its own).
  int addGripper(const PadProperties& pad, double padStiffness);
  GripperBody& gripper(int index) { return grippers_[index]; }
  const GripperBody& gripper(int index) const { return grippers_[index]; }
  int gripperCount() const { return static_cast<int>(grippers_.size()); }

  int addHand();
  HandGrasp& hand(int index) { return hands_[index]; }
  const HandGrasp& hand(int index) const { return hands_[index]; }

  ExternalPush& push() { return push_; }

  // Advance by h: grippers' poses and twists must already describe the end of the step.
  void step(double h);

  // Points of the object in the plane and back.
  Vector2 toWorld(const Vector2& objectPoint) const;
  Vector2 toObject(const Vector2& worldPoint) const;

  // Energy bookkeeping for the passivity test: kinetic + gravitational + bristle elastic, and
  // for compliant grippers their kinetic energy and the arm spring's.
  double mechanicalEnergy() const;
  int lastNewtonIterations() const { return lastIterations_; }
  // Steps whose Newton iteration stopped at kMaxNewtonIterations without converging (the run
  // goes on with the last iterate; a report says how many).
  std::uint64_t unconvergedSteps() const { return unconvergedSteps_; }
  // The largest last Newton update of the object's velocity over those steps (m/s for the
  // linear part, |δv_x| + |δv_y|; rad/s for the angular part; NaN if a step diverged). The
  // remaining error of a linearly converging step is of that order (r/(1 − r) times it, r its
  // rate); the compliant grippers' own unknowns are not in it.
  double largestUnconvergedLinearUpdate() const { return largestUnconvergedLinear_; }
  double largestUnconvergedAngularUpdate() const { return largestUnconvergedAngular_; }
  // Makes gripper `index` a body of its own on a compliant arm. Throws std::invalid_argument for
  // a third one: the implicit step has unknowns for two (it would silently stay rigid).
  void setCompliance(int index, const ArmCompliance& compliance);
  bool frozen() const { return frozen_; }
  // Stops the object (it hit the floor): it no longer moves.
  void freeze() {
    frozen_ = true;
    twist_ = PlanarTwist{};
  }

 private:
  // Unknowns of the implicit step: the object's twist, then each compliant gripper's twist.
  static constexpr int kMaxCompliantGrippers = 2;
  static constexpr int kMaxUnknowns = 3 * (1 + kMaxCompliantGrippers);
  using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxUnknowns, 1>;
  using StateMatrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxUnknowns, kMaxUnknowns>;
  struct Evaluation {
    StateVector force;     // generalised forces: (F_x, F_y, τ about CoG) on the object, then on
                           // each compliant gripper (about its contact centre)
    StateMatrix jacobian;  // ∂force/∂twists
  };
  // The contacts, hands, arms and gravity for a trial twist V: the Newton residual's forces and
  // their Jacobian. Pure: no state changes (commit() does that with the final V).
  void evaluate(const StateVector& velocity, double h, Evaluation& e) const;
  // The state at the end of the step with the solved twist: bristles, normal forces, relative
  // twists, hand forces and anchors.
  void commit(const StateVector& velocity, double h);
  // One gripper's twist and the object's motion relative to it, for a trial twist.
  struct GripperMotion {
    PlanarTwist gripperTwist;
    Vector2 relative = Vector2::Zero();  // object surface at the contact centre, grasp frame
    double relativeRate = 0.0;
  };
  GripperMotion gripperMotion(std::size_t gripper, const StateVector& velocity) const;
  // A hand's friction-limited impedance force for a trial twist.
  struct HandResponse {
    Vector2 arm = Vector2::Zero(), point = Vector2::Zero(), pointVelocity = Vector2::Zero();
    Vector2 demand = Vector2::Zero();            // force on the object (limited)
    double torque = 0.0;                         // about the CoG (limited)
    double forceScale = 1.0, torqueScale = 1.0;  // < 1 while the skin slips
    double gain = 0.0, torqueGain = 0.0;
  };
  HandResponse handResponse(const HandGrasp& hand, const StateVector& velocity, double h) const;
  int unknowns() const;
  double gripperNormalForce(const GripperBody& gripper) const;

  RigidObject object_;
  PlanarPose pose_;
  PlanarTwist twist_;
  std::vector<GripperBody> grippers_;
  std::vector<HandGrasp> hands_;
  ExternalPush push_;
  std::vector<int> column_;  // per gripper: first unknown of its twist, −1 when rigid
  Evaluation evaluation_;
  int lastIterations_ = 0;
  bool lastConverged_ = true;
  std::uint64_t unconvergedSteps_ = 0;
  double largestUnconvergedLinear_ = 0.0;
  double largestUnconvergedAngular_ = 0.0;
  bool frozen_ = false;
};

}  // namespace handover::drivers::sim
