// The simulated world: the grasp plant with its robots (gripper, arm and fingertip sensors as
// device ports) and human partners, advanced in lockstep by the worker (fixed plant substeps per
// tick, no sleeping), deterministic for a given seed. Also the ground truth a scenario is scored
// against (object pose, true slip, drop), which the controller never reads.
#pragma once

#include <memory>
#include <vector>

#include "drivers/sim/arm_model.hpp"
#include "drivers/sim/fingertip_sensor_model.hpp"
#include "drivers/sim/grasp_plant.hpp"
#include "drivers/sim/gripper_model.hpp"
#include "drivers/sim/human_partner.hpp"
#include "drivers/sim/scenario_spec.hpp"

namespace handover::drivers::sim {

struct RobotTruth {
  double gripForce = 0.0;  // N, sum of the two fingers' true normal forces
  std::array<double, 2> normalForce{0.0, 0.0};
  PlanarTwist slip;                               // object relative to the fingers, grasp frame
  std::array<core::Wrench, 2> fingertipWrench{};  // true loads, sensor frames
  bool inContact = false;
};

struct WorldTruth {
  double time = 0.0;
  PlanarPose objectPose;
  PlanarTwist objectTwist;
  bool dropped = false;
  std::vector<RobotTruth> robots;
  double giverHandForce = 0.0;     // N, |force| of the giver's hand on the object
  double receiverHandForce = 0.0;  // N
};

class SimWorld {
 public:
  static constexpr double kFloorDrop = 0.3;  // m below its start the object counts as dropped

  explicit SimWorld(const ScenarioSpec& scenario);

  const ScenarioSpec& scenario() const { return scenario_; }
  double time() const { return time_; }
  double plantStep() const { return scenario_.plantStep; }

  // Advance by `period` in whole plant steps (the remainder carries to the next call).
  void step(double period);

  int robotCount() const { return static_cast<int>(robots_.size()); }
  FingertipSensorPort& sensors(int robot) { return *robots_[robot].sensors; }
  GripperPort& gripper(int robot) { return *robots_[robot].gripper; }
  ArmPort& arm(int robot) { return *robots_[robot].arm; }
  FingertipSensorModel& sensorModel(int robot) { return *robots_[robot].sensors; }
  GripperModel& gripperModel(int robot) { return *robots_[robot].gripper; }
  ArmModel& armModel(int robot) { return *robots_[robot].arm; }

  // The R2H receiver's timeline starts (the robot presents the object).
  void startReceiver();
  // Whether the scenario's partner grip profile drives robot 1 (true until a controller does).
  void setPartnerScripted(bool scripted) { partnerScripted_ = scripted; }
  const HumanGiver* giver() const { return giver_.get(); }
  const HumanReceiver* receiver() const { return receiver_.get(); }

  GraspPlant& plant() { return plant_; }
  const GraspPlant& plant() const { return plant_; }
  const WorldTruth& truth() const { return truth_; }

 private:
  struct Robot {
    int body = -1;  // gripper index in the plant
    std::unique_ptr<GripperModel> gripper;
    std::unique_ptr<ArmModel> arm;
    std::unique_ptr<FingertipSensorModel> sensors;
  };
  void substep();
  void updateTruth();
  double partnerGripReference(double t) const;

  ScenarioSpec scenario_;
  GraspPlant plant_;
  std::vector<Robot> robots_;
  std::unique_ptr<HumanGiver> giver_;
  std::unique_ptr<HumanReceiver> receiver_;
  int giverHand_ = -1;
  int receiverHand_ = -1;
  double time_ = 0.0;
  double pending_ = 0.0;
  double startHeight_ = 0.0;
  bool partnerScripted_ = true;
  WorldTruth truth_;
};

RigidObject rigidObjectFor(const ObjectPhysics& physics);

}  // namespace handover::drivers::sim
