// Assembly and lockstep stepping of the simulated world.
#include "drivers/sim/sim_world.hpp"

#include <cmath>

namespace handover::drivers::sim {

const char* taskKindName(TaskKind kind) {
  switch (kind) {
    case TaskKind::H2R:
      return "h2r";
    case TaskKind::R2H:
      return "r2h";
    case TaskKind::H2RThenR2H:
      return "h2r+r2h";
    case TaskKind::R2R:
      return "r2r";
  }
  return "unknown";
}

RigidObject rigidObjectFor(const ObjectPhysics& physics) {
  RigidObject object;
  object.mass = physics.mass;
  object.width = physics.width;
  object.halfExtent = 0.5 * physics.extent;
  object.inertia = physics.shape == "cylinder"
                       ? cylinderInertia(physics.mass, physics.extent.x(), physics.extent.y())
                       : boxInertia(physics.mass, physics.extent.x(), physics.extent.y());
  return object;
}

SimWorld::SimWorld(const ScenarioSpec& scenario)
    : scenario_(scenario), plant_(rigidObjectFor(scenario.object)) {
  plant_.objectPose().position = scenario.objectStart;
  plant_.objectPose().angle = 0.0;
  startHeight_ = scenario.objectStart.y();
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    const RobotSpec& spec = scenario.robots[i];
    Robot robot;
    robot.body = plant_.addGripper(spec.pad, spec.padStiffness);
    PlanarPose pose;
    pose.position = plant_.toWorld(spec.graspPoint) + spec.startOffset;
    pose.angle = spec.graspAngle;
    const double width = spec.startsHolding
                             ? scenario.object.width - spec.initialGrip / spec.padStiffness
                             : spec.gripper.maxWidth;
    robot.gripper = std::make_unique<GripperModel>(spec.gripper, width);
    robot.arm = std::make_unique<ArmModel>(spec.arm, pose);
    robot.sensors = std::make_unique<FingertipSensorModel>(spec.sensor, scenario.plantStep,
                                                           scenario.seed, 10 + i);
    if (spec.startsHolding) {
      GripperCommand hold;
      hold.kind = GripperCommand::Kind::Force;
      hold.forceReference = spec.initialGrip;
      robot.gripper->command(hold);
    }
    GripperBody& body = plant_.gripper(robot.body);
    body.pose = pose;
    body.reference = pose;
    plant_.setCompliance(robot.body, spec.compliance);
    body.fingerWidth = width;
    robots_.push_back(std::move(robot));
  }
  if (scenario.giver.enabled) {
    giverHand_ = plant_.addHand();
    giver_ = std::make_unique<HumanGiver>(scenario.giver, scenario.seed, giverHand_);
    giver_->start(plant_);
  }
  if (scenario.receiver.enabled) {
    receiverHand_ = plant_.addHand();
    receiver_ = std::make_unique<HumanReceiver>(scenario.receiver, scenario.seed, receiverHand_);
    if (scenario.task == TaskKind::R2H) receiver_->start(0.0);
  }
  truth_.robots.resize(robots_.size());
  updateTruth();
}

void SimWorld::startReceiver() {
  if (receiver_ && !receiver_->started()) receiver_->start(time_);
}

double SimWorld::partnerGripReference(double t) const {
  const auto& profile = scenario_.partnerGripProfile;
  if (profile.empty()) return 0.0;
  if (t <= profile.front().time) return profile.front().force;
  for (std::size_t i = 1; i < profile.size(); ++i) {
    if (t <= profile[i].time) {
      const double span = profile[i].time - profile[i - 1].time;
      const double a = span > 0.0 ? (t - profile[i - 1].time) / span : 1.0;
      return profile[i - 1].force + a * (profile[i].force - profile[i - 1].force);
    }
  }
  return profile.back().force;
}

void SimWorld::step(double period) {
  pending_ += period;
  const double h = scenario_.plantStep;
  while (pending_ >= h - 1e-12) {
    substep();
    pending_ -= h;
  }
}

void SimWorld::substep() {
  const double h = scenario_.plantStep;
  time_ += h;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& robot = robots_[i];
    if (i == 1 && partnerScripted_ && !scenario_.partnerGripProfile.empty()) {
      GripperCommand scripted;
      scripted.kind = GripperCommand::Kind::Force;
      scripted.forceReference = partnerGripReference(time_);
      robot.gripper->command(scripted);
    }
    robot.arm->step(time_, h);
    GripperBody& body = plant_.gripper(robot.body);
    body.reference = robot.arm->pose();  // the arm commands; a compliant gripper follows
    body.referenceTwist = robot.arm->twist();
    robot.gripper->step(time_, h, truth_.robots[i].gripForce);
    body.fingerWidth = robot.gripper->width();
  }
  const double robotGrip = robots_.empty() ? 0.0 : truth_.robots[0].gripForce;
  if (giver_) giver_->update(time_, h, plant_, robotGrip);
  if (receiver_) receiver_->update(time_, h, plant_, robotGrip > 0.1);
  plant_.step(h);
  if (!truth_.dropped && plant_.objectPose().position.y() < startHeight_ - kFloorDrop) {
    truth_.dropped = true;
    plant_.freeze();
  }
  updateTruth();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    robots_[i].sensors->record(time_, truth_.robots[i].fingertipWrench);
    // The robot measures where its gripper really is (joint encoders), not where it was sent.
    const GripperBody& body = plant_.gripper(robots_[i].body);
    robots_[i].arm->setMeasured(body.pose, body.twist);
  }
}

void SimWorld::updateTruth() {
  truth_.time = time_;
  truth_.objectPose = plant_.objectPose();
  truth_.objectTwist = plant_.objectTwist();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const GripperBody& body = plant_.gripper(robots_[i].body);
    RobotTruth& r = truth_.robots[i];
    r.normalForce = body.normalForce;
    r.gripForce = body.normalForce[0] + body.normalForce[1];
    r.slip = body.relativeTwist;
    r.inContact = body.normalForce[0] > 0.0 && body.normalForce[1] > 0.0;
    for (int finger = 0; finger < 2; ++finger) {
      const PadLoad& load = body.pads[finger].fingertipLoad();
      const double sign = finger == 0 ? 1.0 : -1.0;  // finger 1's frame: diag(−1, 1, −1)
      r.fingertipWrench[finger].force = {sign * load.force.x(), load.force.y(),
                                         body.normalForce[finger]};
      r.fingertipWrench[finger].torque = {0.0, 0.0, sign * load.torsion};
    }
  }
  truth_.giverHandForce = giverHand_ >= 0 ? plant_.hand(giverHand_).force.norm() : 0.0;
  truth_.receiverHandForce = receiverHand_ >= 0 ? plant_.hand(receiverHand_).force.norm() : 0.0;
}

}  // namespace handover::drivers::sim
