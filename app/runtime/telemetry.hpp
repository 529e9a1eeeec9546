// One tick of the worker as a fixed-size record (DESIGN.md step 5): every signal the controller
// saw, estimated and commanded, the loop's timing and, with a simulated source, the ground truth.
// The worker pushes it into an SpscRing; the recorder and the GUI drain it. The column table names
// every signal with its unit for CSV headers and plots.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace handover::app {

// "No value": the NaN that telemetry, metrics and reports use for a figure that does not exist.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

constexpr int kMaxRobots = 2;

struct RobotTelemetry {
  // What the fingertip sensors reported this tick (the newest sample), sensor frames.
  double wrench[2][6] = {};  // per finger: f_x, f_y, f_z (N), τ_x, τ_y, τ_z (N·m)
  double sensorStamp = 0.0;  // s
  std::uint32_t sensorSequence = 0;
  std::uint8_t sensorStatus = 0;  // drivers::DeviceStatus
  bool sampleFresh = false;       // a new, finite sample within the staleness limit
  // Estimates (SPEC §1–2).
  double fingerCor[2] = {};          // c̃ per finger
  double gripForce = 0.0;            // f_n = Σ f_n,i (N)
  double tangentialForce = 0.0;      // Σ f_t,i (N)
  double torsion = 0.0;              // τ_n,0 − τ_n,1 (N·m)
  double minGripForce = 0.0;         // f_nLS (N)
  double slipVelocity = 0.0;         // ω (rad/s)
  double virtualSlipVelocity = 0.0;  // ω_g (rad/s)
  double virtualAngle = 0.0;         // ϑ_g (rad)
  double verticalForce = 0.0;        // f_z^w (N)
  double pullForce = 0.0;            // f_pull (N)
  bool estimateValid = false;
  // Decisions and commands.
  std::uint8_t fsmState = 0;   // the machine's state enum
  std::uint8_t gripMode = 0;   // core::GripMode applied
  std::uint8_t armMotion = 0;  // core::fsm::ArmMotionKind
  bool servoEnabled = false;
  bool faultHold = false;
  double gripReference = 0.0;       // N
  double dynamicForce = 0.0;        // f_nd (N)
  double servoError = 0.0;          // ‖e‖ (m)
  std::uint32_t visionFrames = 0;   // frameCount of the VisionOutput read this tick (0: none)
  bool visionGraspReached = false;  // that output's graspReached (and it was usable)
  // Stale vision (SimHandoverTask::visionStaleTicks): the servo needed the camera and its newest
  // output was too old, or none had come by then; it was not used and the arm stopped.
  bool visionStale = false;
  std::uint32_t visionStaleTicks = 0;  // such ticks since the task started (never reset)
  // Devices.
  double gripperWidth = 0.0;                        // m
  double gripperMeasuredForce = 0.0;                // N
  double armPosition[3] = {};                       // m, world
  double armOrientation[4] = {1.0, 0.0, 0.0, 0.0};  // quaternion w, x, y, z (world from grasp)
  // Ground truth (simulation only; NaN with real devices).
  double trueGripForce = 0.0;     // N
  double trueSlipSpeed = 0.0;     // m/s, object w.r.t. the fingers at the contact centre
  double trueSlipRate = 0.0;      // rad/s
  double trueMinGripForce = 0.0;  // N, the plant's own minimum grip for the current load
                                  // (refreshed every 50 ms; sum of both fingers)
  bool trueContact = false;       // both fingers touch the object
  double trueSupport = 0.0;       // N, upward force this robot's fingers put on the object
  std::uint8_t machine = 0;       // which state machine runs: 0 none, 1 H2R, 2 R2H,
                                  // 3 R2R giver, 4 R2R receiver
  std::uint8_t holdReason = 0;    // HoldReason while in a safe hold, 0 otherwise
  double guardNoise = 0.0;        // N, σ_g: the measured noise on f_z^w and f_pull (SPEC §6;
                                  // 0 until the run's noise window is over)
  std::uint8_t noiseRefusal = 0;  // NoiseRefusal: the force σ_g hides (a ForceNoise hold)
  // The FsmInputs of this tick that do not follow from the wrenches and the arm orientation
  // (recorded so that app/recording/replay can drive a fresh machine with them).
  bool inputValid = false;              // FsmInputs::valid (fresh, finite samples, no fault)
  bool visionValid = false;             // FsmInputs::visionValid
  bool servoTrajectoryEnded = false;    // FsmInputs::servoTrajectoryEnded
  std::uint32_t armMotionId = 0;        // the relative motion commanded this tick (0: none)
  std::uint32_t completedMotionId = 0;  // FsmInputs::completedMotionId (ArmState)
  double retreatDirection[3] = {};      // FsmInputs::retreatDirection (unit, world)
  double regraspDirection[3] = {};      // FsmInputs::regraspDirection (unit, world)
  double presentDisplacement[3] = {};   // FsmInputs::presentDisplacement (m, world)
  // Per finger, the load on its own limit surface (SPEC §1, the paper's Figure 3): normalised
  // by the finger's maximum loads of Eq. 8, f̃_t = f_t/(μ·f_n) ≥ 0 and τ̃_n = τ_n/τ_nmax (signed),
  // the LS point at the finger's CoR c̃ (fingerCor) and the f_nLS it implies.
  double fingerNormalForce[2] = {};       // f_n,i (N)
  double fingerNormalisedForce[2] = {};   // f̃_t,i
  double fingerNormalisedTorque[2] = {};  // τ̃_n,i
  double fingerMinGripForce[2] = {};      // f_nLS,i (N, without the margin m_s)
  bool fingerLoaded[2] = {};              // ContactStatus::Loaded (the normalised load exists)
  bool fingerInside[2] = {};              // the load is inside the finger's LS
  // Values the guards compare against (NaN until the machine has captured them).
  double initialVerticalForce = std::numeric_limits<double>::quiet_NaN();  // f_z,i^w (N), R2H
  double initialGripForce = std::numeric_limits<double>::quiet_NaN();      // f_n,i (N), R2R giver
  double visionStamp = 0.0;  // s, frame time of the VisionOutput read this tick (0: none)
  // The controller holds the object by its own estimate: both fingers in contact, the measured
  // grip at least r_c·f_n,min and the fingertips trusted. While it does, the grip reference
  // never lags f_nLS unless the grip lets go or slips on purpose (docs/safety.md).
  bool grasping = false;
  // drivers::SampleFaultKind of a sample the port checks rejected this tick (0: none).
  std::uint8_t rejectedSample = 0;
};

struct TelemetryRecord {
  std::uint64_t tick = 0;
  double time = 0.0;                   // s, source clock
  std::uint32_t parameterVersion = 0;  // the snapshot this tick ran with
  double period = 0.0;                 // s, measured since the previous tick
  double execution = 0.0;              // s, time spent in the tick
  bool overrun = false;
  std::uint8_t robotCount = 1;
  RobotTelemetry robots[kMaxRobots];
  // World truth (simulation only).
  double objectPosition[2] = {};  // m, plane
  double objectAngle = 0.0;       // rad
  bool dropped = false;
  double giverHandForce = 0.0;       // N
  double receiverHandForce = 0.0;    // N
  double giverHandSupport = 0.0;     // N, upward force of the giver's hand on the object
  double receiverHandSupport = 0.0;  // N, upward force of the receiver's hand
  std::uint8_t giverPhase = 0;       // drivers::sim::HumanGiver::Phase
  std::uint8_t receiverPhase = 0;    // drivers::sim::HumanReceiver::Phase
  double objectWeight = 0.0;         // N (truth: m·g)
};

struct TelemetryColumn {
  std::string name;  // CSV header, e.g. "r0.grip_force"
  std::string unit;  // "N", "rad/s", "1" …
  double (*read)(const TelemetryRecord&, int robot) = nullptr;
  int robot = -1;  // −1: a whole-record column
  // Stores a value read back from a recording (integers and flags converted from the double).
  void (*write)(TelemetryRecord&, int robot, double value) = nullptr;
};

// Every column of a recording with `robotCount` robots, in a fixed order.
std::vector<TelemetryColumn> telemetryColumns(int robotCount);

}  // namespace handover::app
