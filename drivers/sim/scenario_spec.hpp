// A scenario of the simulated world as plain values: the object, the robots with their pads,
// grippers, arms and sensors, and the partners' behaviour with their timings. Read from
// resources/scenarios/*.json by app/config/scenario_file.cpp; resolved against the object
// database there, so the simulator needs no file I/O.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "drivers/sim/arm_model.hpp"
#include "drivers/sim/contact_patch.hpp"
#include "drivers/sim/fingertip_sensor_model.hpp"
#include "drivers/sim/grasp_plant.hpp"
#include "drivers/sim/gripper_model.hpp"

namespace handover::drivers::sim {

enum class TaskKind : std::uint8_t { H2R, R2H, H2RThenR2H, R2R };
const char* taskKindName(TaskKind kind);

struct ObjectPhysics {
  std::string id = "A";
  std::string shape = "cylinder";  // "box" or "cylinder" (axis along object y)
  double mass = 0.29;              // kg
  double width = 0.065;            // m along the grasp axis
  Vector2 extent{0.065, 0.2};      // m, in-plane sizes along object x, y
  Vector2 graspToCog{0.0, -0.03};  // m, CoG from the default grasp point (object frame)
};

// What the robot's controller believes of its fingertips' friction on the object (the object
// database's entry, paper Table 1). The plant never reads it: its own pad may differ.
struct FrictionBelief {
  double mu = 0.85;                // μ (Eq. 8)
  double delta = 1.83e-3;          // δ (m·N^−γ)
  double viscousPerArea = 3.47e8;  // β_a (Eq. 11, N·s/m³)
  double sigma1 = 0.0;  // σ1 at c̃ = 0 (N·m·s/rad, docs/method.md §9.1, × (1 + 2c̃²)); 0: Eq. 11
};

struct RobotSpec {
  std::string robot = "iiwa";    // whose fingertips (friction entry of the object database)
  FrictionBelief belief;         // the controller's model (objects.json)
  PadProperties pad;             // the plant's own pad: by default the belief, overridable
  double padStiffness = 4000.0;  // N/m per fingertip
  GripperModelParameters gripper;
  ArmModelParameters arm;
  ArmCompliance compliance;  // how the arm holds the gripper (Cartesian impedance)
  FingertipSensorParameters sensor;
  Vector2 graspPoint{0.0, 0.03};  // m, where this robot grasps, object frame (CoG at origin)
  double graspAngle = -1.5707963267948966;  // rad, grasp frame angle in the plane
  Vector2 startOffset{0.0, 0.0};  // m, initial gripper position relative to the grasp point
  bool startsHolding = false;     // fingers closed on the object at t = 0
  double initialGrip = 4.0;       // N (sum), when startsHolding
};

struct ReactionTime {
  double mean = 0.25;       // s
  double deviation = 0.05;  // s
};

struct HumanGiverSpec {
  bool enabled = false;
  Vector2 handPoint{0.0, -0.07};  // m, object frame
  double gripForce = 10.0;        // N
  double friction = 1.0;
  double stiffness = 300.0;  // N/m
  // m, peak: a normal postural hand tremor, modal 0.01 g at ≈ 7–8 Hz (Wade et al. 1982,
  // Arch Neurol 39:358) ≈ 0.04 mm at 8 Hz
  double tremorAmplitude = 0.00004;
  double tremorFrequency = 8.0;   // Hz
  double rotationTime = -1.0;     // s (< 0: none): turn the object while the robot approaches
  double rotationAngle = 0.0;     // rad, the peak of the turn: out and back over its duration
  double rotationDuration = 1.0;  // s
  double moveTime = -1.0;         // s (< 0: none): move just before the grasp
  Vector2 moveDisplacement{0.0, 0.0};
  double moveDuration = 0.5;
  double shareAfterGrasp = 0.6;  // share of the weight the giver keeps once the robot holds
  double cueThreshold = 1.5;     // N of unexpected hand force that the giver feels as the cue
  // s after it sees the robot's fingers close in which the giver takes what it feels for the
  // contact itself, not for a cue.
  double contactDiscountTime = 0.1;
  ReactionTime reaction;
  double releaseDuration = 0.15;  // s to open the hand
};

struct TouchEvent {
  double time = 0.0;          // s after the receiver phase starts
  Vector2 force{0.0, 0.0};    // N on the object (plane)
  double duration = 0.2;      // s
  Vector2 point{0.0, -0.05};  // object frame
};

struct ShareEvent {
  double time = 0.0;      // s after the receiver phase starts
  double fraction = 0.6;  // of the weight
  double rampTime = 0.4;  // s
};

struct PullEvent {
  double time = -1.0;  // s after the receiver phase starts (< 0: never pulls)
  bool upward = true;  // up (Eq. 16 ψ_z part) or out of the gripper (ψ_p part)
  double force = 2.0;  // N beyond the share
  double rampTime = 0.3;
  double speed = 0.1;  // m/s the hand moves away once it has the object
};

struct HumanReceiverSpec {
  bool enabled = false;
  Vector2 handPoint{0.0, -0.07};
  double gripForce = 10.0;
  double friction = 1.0;
  double stiffness = 300.0;
  // s, time constant with which the receiver brings the upward force its hand carries to the load
  // it means to carry (its share, the whole weight, an upward pull) while the robot still holds the
  // object, by moving the hand's equilibrium point, as a person regulates the load felt in the
  // hand. 0: a pure spring about the point where the hand took hold (it then carries ≈ 9 % less
  // than it means to against the robot's 3000 N/m arm).
  double loadRegulationTime = 0.15;
  std::vector<TouchEvent> touches;
  std::vector<ShareEvent> shares;
  std::vector<double> withdrawals;  // s: lets go without pulling
  PullEvent pull;
  double timingJitter = 0.0;  // s, standard deviation added to every event time (seeded)
};

struct GripProfilePoint {
  double time = 0.0;   // s
  double force = 0.0;  // N (sum)
};

struct ScenarioSpec {
  int version = 1;
  std::string name;
  TaskKind task = TaskKind::H2R;
  double duration = 20.0;  // s
  std::uint64_t seed = 1;
  double plantStep = 0.001;  // s, the plant's fixed integration step
  ObjectPhysics object;
  Vector2 objectStart{0.5, 1.0};  // m, CoG position in the plane at t = 0
  std::vector<RobotSpec> robots;  // [0] the robot under control; [1] the R2R partner robot
  HumanGiverSpec giver;
  HumanReceiverSpec receiver;
  std::vector<GripProfilePoint> partnerGripProfile;  // R2R partner until its FSM drives it
};

}  // namespace handover::drivers::sim
