// The value types shared by the four handover state machines of docs/method.md §5 / paper §3
// (Figure 4): what they read each tick (FsmInputs), what they return (FsmOutput) and how they log a
// transition.
//
// FsmInputs — one tick's estimates, SI units, filled by the runtime before step():
//   time                 s    the tick's time on the source's monotonic clock (stamps events)
//   period               s    the loop period h (> 0): integrates ϑ_g and the settle timers
//   valid                     false when any tactile/gripper/arm sample is stale or non-finite or a
//                             device reports a fault; the machines then hold (see "Faults")
//   verticalForce        N    f_z^w: object load on the gripper along world z (z up). NEGATIVE
//                             while the gripper holds the weight (grasp/grasp_wrench.hpp)
//   pullForce            N    f_pull: load along y_pull, the grasp y axis projected on the world xy
//                             plane; POSITIVE when the object is pulled out of the gripper,
//                             negative when pushed in. Ignored (taken as 0) when !pullDefined
//   pullDefined               false when the grasp y axis is (nearly) vertical: no pull direction
//   gripForce            N    f_n measured: sum of both fingers' normal forces
//   minGripForce         N    f_nLS of the grasp's measured load, with m_s (the estimator's)
//   gripForceReference   N    the grip controller's current reference (after the previous tick)
//   contacts                  fingers in contact (0..2: each finger's f_n ≥ contact threshold)
//   slipVelocity         rad/s ω of the slip observer (Eqs. 9–11), real μ
//   virtualSlipVelocity  rad/s ω_g of the virtual observer (μ_virtual = κ·μ); R2R giver only. The
//                             giver integrates ϑ_g = ∫ω_g dt itself (Eq. 18)
//   insideContractedLimitSurface  every touching finger's load, translation included, inside its
//                             contracted (κ·μ) LS; R2R giver only (its load abort, docs/method.md
//                             §9.4)
//   visionValid               the visual servo tracks the object (features fresh; not "object
//   lost") servoTrajectoryEnded      the time-varying reference of Eq. 5 has reached t_f
//   servoErrorNorm       m    ‖e‖ of Eq. 1 (the servo's norm definition)
//   completedMotionId         ArmState::completedMotionId: the last relative motion the arm
//   finished retreatDirection          unit vector, world: from the partner towards this robot
//   ("backward").
//                             Suggested default: −y_pull of this robot's grasp frame
//   regraspDirection          unit vector, world: along the object towards its centre of gravity
//                             (R2R receiver Regrasp; from the scenario)
//   presentDisplacement  m    world: where the R2R giver moves the object to present it to the
//                             receiver's camera; zero = already presented
//
// Sign conventions: Eq. 14 f_z^w > ν_s·f_z,i^w and Eq. 15 f_z^w < ν_w·f_z,i^w compare two negative
// numbers (less weight on the robot = f_z^w closer to 0). Eq. 16 f_z^w > ψ_z means the partner
// lifts the object (f_z^w positive); f_pull > ψ_p (Eqs. 16, 17) a pull out of the gripper; f_pull <
// −ψ_p (Eq. 19) a push into it.
//
// Faults: a tick with !valid or a non-finite value the machine needs is a fault tick: no guard is
// evaluated, no transition happens, the grip directive is Hold (keep the current reference), the
// arm stops and the servo is off. A relative motion cut short by a fault is issued again, with a
// new id, on the next good tick. While servoing (H2R Init/Grasp, R2R receiver Init servoing and
// closing) "object lost" (!visionValid or a non-finite ‖e‖) is a fault too: the arm stops, no guard
// fires, and the gripper does not close further — Hold while open, and while closing a FixedForce
// frozen at the measured grip force (at most the closing force).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>

#include "core/control/grip_controller.hpp"

namespace handover::core::fsm {

struct FsmInputs {
  double time = 0.0;                         // s
  double period = 0.002;                     // s, h
  bool valid = false;                        // a default-constructed input is a fault tick
  double verticalForce = 0.0;                // f_z^w (N), < 0 holding the weight
  double pullForce = 0.0;                    // f_pull (N), > 0 pulled out
  bool pullDefined = true;                   // y_pull exists
  double gripForce = 0.0;                    // f_n measured (N)
  double minGripForce = 0.0;                 // f_nLS of the grasp's load (N, with m_s)
  double gripForceReference = 0.0;           // f_n reference (N)
  int contacts = 0;                          // fingers in contact
  double slipVelocity = 0.0;                 // ω (rad/s)
  double virtualSlipVelocity = 0.0;          // ω_g (rad/s)
  bool insideContractedLimitSurface = true;  // every touching finger's load inside the κ·μ LS
  bool visionValid = false;                  // object tracked
  bool servoTrajectoryEnded = false;         // t ≥ t_f of Eq. 5
  double servoErrorNorm = 0.0;               // ‖e‖ (m)
  std::uint32_t completedMotionId = 0;       // from ArmState
  Eigen::Vector3d retreatDirection = Eigen::Vector3d::Zero();     // unit, world
  Eigen::Vector3d regraspDirection = Eigen::Vector3d::Zero();     // unit, world
  Eigen::Vector3d presentDisplacement = Eigen::Vector3d::Zero();  // m, world
};

// What the arm is to do this tick. Relative motions map onto drivers::ArmCommand::RelativeMotion
// (displacement, duration, returnToStart, motionId): the runtime sends one command per new
// motionId; the machine repeats the same directive every tick until the arm reports that id in
// completedMotionId.
enum class ArmMotionKind : std::uint8_t {
  Stop,      // decelerate to rest and stay (ArmCommand::Stop)
  Servo,     // follow the visual servo's twist (Eq. 4) (ArmCommand::Twist)
  Cue,       // haptic cue: out by displacement, then back (returnToStart)
  MoveBack,  // H2R haptic cue: move away from the giver and stay there
  Regrasp,   // R2R receiver: slide regraspDistance towards the centre of gravity
  Present,   // R2R giver: bring the object into the receiver camera's field of view
  Comply,    // follow ArmDirective::velocity (ArmCommand::Twist): the R2R receiver's unloading
};

const char* armMotionKindName(ArmMotionKind kind);

struct ArmDirective {
  ArmMotionKind kind = ArmMotionKind::Stop;
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();  // m, world (relative motions)
  double duration = 0.0;       // s, for the outward leg (a cue takes as long again to return)
  bool returnToStart = false;  // true for Cue
  std::uint32_t motionId = 0;  // 0 unless a relative motion
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s, world (Comply)

  bool isRelativeMotion() const {
    return kind == ArmMotionKind::Cue || kind == ArmMotionKind::MoveBack ||
           kind == ArmMotionKind::Regrasp || kind == ArmMotionKind::Present;
  }
};

// One named value that fired a guard. Names are string literals.
struct GuardValue {
  const char* name = nullptr;
  double value = 0.0;
};

// A logged transition (docs/method.md §5: time, guard and the values that fired it). Fixed size.
struct TransitionEvent {
  static constexpr int kMaxValues = 3;
  double time = 0.0;           // s, FsmInputs::time of the tick
  const char* machine = "";    // "H2R", "R2H", "R2R giver", "R2R receiver"
  const char* from = "";       // state name before
  const char* to = "";         // state name after
  std::uint8_t fromState = 0;  // the state enum's value before
  std::uint8_t toState = 0;    // and after
  const char* guard = "";      // "Eq. 14" … or a named condition ("grasp reached")
  std::array<GuardValue, kMaxValues> values{};
  int valueCount = 0;

  // The value of that name, or NaN when absent.
  double value(const char* name) const;
};

// What one step() returns.
struct FsmOutput {
  GripDirective grip;         // for core::GripController::step
  ArmDirective arm;           //
  bool servoEnabled = false;  // the visual servo runs (and arm.kind == Servo)
  bool faultHold = false;     // this tick was handled by the safe behaviour (see "Faults")
  std::optional<TransitionEvent> transition;
};

}  // namespace handover::core::fsm
