// Every tunable number of the controller in one flat value type (docs/method.md §6), the binding of
// each to its key in resources/parameters.json, and the views the individual components take.
// Object-dependent friction (μ, β_a, δ) comes from the object database, not from here.
#pragma once

#include <span>
#include <string_view>

#include "core/control/grip_controller.hpp"
#include "core/estimation/grasp_estimator.hpp"

namespace handover::core {

struct ControlParameters {
  // contact model (docs/method.md §1)
  double pressureExponent = 4.0;   // k
  double radiusExponent = 0.254;   // γ
  double staticMargin = 1.1;       // m_s (the authors' 1.1; docs/method.md §1)
  double contactThreshold = 0.03;  // N
  // observer (docs/method.md §2)
  double observerGain = 4000.0;       // l
  double bristleStiffness = 50.0;     // σ0
  double virtualFrictionScale = 0.9;  // κ
  // grip control (docs/method.md §3)
  double proportionalGain = 13.0;  // K_p
  double integralGain = 50.0;      // K_i
  double integratorDcGain = 35.0;  // K_dc
  double closingGripForce = 0.5;   // N, f_n,min: the closing force and SA's lower bound
  double maxGripForce = 20.0;      // N
  double pivotFilter = 0.006;      // α at 500 Hz
  double releaseRate = 0.3;        // N/s
  double slidingForce = 1.0;       // N
  // k_cue (ours, 0 = off): when the H2R receiver sends its MoveBack cue it knows the giver will
  // let go, so SA keeps the grip at least k_cue·f_nLS of the shared load it feels then — the whole
  // weight's minimum if it carries 1/k_cue of it — through the giver's hand-off: until its carried
  // load −f_z^w has risen by Δ_h over the most it carried while the MoveBack moved and T_h more
  // have passed, or T_w after the cue (fsm::CueGripFloor).
  double cueLoadFactor = 0.0;
  double cueHandOffLoad = 0.3;  // N, Δ_h: the rise of −f_z^w that is the giver's hand-off
  double cueHoldTime = 0.5;     // s, T_h: the floor's time after the hand-off (the swing)
  double cueWaitTime = 1.5;     // s, T_w: the floor's longest time after the cue
  // τ_relax (ours, 0 = off): SA dynamic's reference rises with Eq. 12 at once and falls with this
  // time constant (a load that swings faster than the 50 Hz gripper loop is held at its peaks).
  double gripRelaxTime = 0.0;
  double loopRate = 500.0;  // Hz
  // visual servo (docs/method.md §4)
  double servoGain = 1.0;            // λ
  double servoTolerance = 0.002;     // ε_v (m)
  double servoTrajectoryTime = 3.0;  // t_f (s)
  // state machines (docs/method.md §5)
  double shareRatio = 0.5;               // ν_s (Eq. 14)
  double withdrawRatio = 0.98;           // ν_w (Eq. 15)
  double liftThreshold = 1.0;            // ψ_z (Eq. 16, N)
  double pullThreshold = 0.6;            // ψ_p (Eqs. 16, 17, 19, N)
  double virtualAngleThreshold = 0.087;  // ψ_ϑ (Eq. 18, rad)
  double slipVelocityThreshold = 0.05;   // ψ_ω (Eq. 20, rad/s)
  double regraspDistance = 0.025;        // m, R2R receiver Regrasp
  double cueBaselineTime = 0.5;  // s, T_b: the R2R cue guards' f_pull baseline lag (≤ 0: absolute)
  // T_κ (ours, 0 = off, docs/method.md §9.4): the R2R giver also aborts a release when its
  // measured load, translation included, stays outside its contracted LS (κ·μ) this long while
  // the grip is above f_n,min.
  double giverLoadAbortTime = 0.0;
  // state-machine arm motions and timers (docs/method.md §5: cues, MoveBack, Regrasp, "load
  // stable")
  double cueDistance = 0.002;  // m, each haptic cue (out and back)
  double cueDuration = 0.2;    // s, each way of a cue
  double moveBackDistance =
      0.005;  // m, H2R MoveBack (docs/method.md §5 "short move"; see parameters.json)
  double moveBackDuration = 0.1;     // s (see parameters.json)
  double regraspDuration = 4.0;      // s, R2R receiver Regrasp slide (paper: 2.5 cm in ≈ 4 s)
  double presentDuration = 1.0;      // s, R2R giver presentation
  double settleTime = 0.1;           // s, |ω| < ψ_ω this long = "load stable"
  double shareTime = 20.0;           // s, R2R receiver: least time in SA after its grasp before
                                     // its cue, for the load to settle between the two grasps
  double unloadGain = 3e-4;          // m/(N·s), R2R receiver: arm speed per N of f_pull while it
                                     // lets go of the preload between the grasps (0: no unloading)
  double unloadTime = 5.0;           // s, the longest the unloading lasts
  double contactConfirmTime = 0.03;  // s, a grasp contact (and the R2R giver's released grip)
                                     // must hold this long to count: with a 0.2 N mean sensor error
                                     // one sample over 0.5 N is no contact
  double contactForceRatio = 0.8;    // r_c (ours): the grasp contact guard fires at r_c·f_n,min,
                                     // under the f_n,min the closing commands, so a grip settled
                                     // at f_n,min (after a hold) never hovers on the threshold
  double stateOverdueTime = 3.0;     // s (ours): a state that waits on the robot's own action
                                     // (H2R Grasp and MoveBack, the R2R receiver's closing) this
                                     // long with both fingers in contact is logged as overdue
  double releaseArmTime = 0.5;       // s, R2H: least time in Sharing before Eq. 16 is armed
  double releaseCueTime = 0.0;       // s, R2H: how long Eq. 16 must hold before Release
  double releaseOnsetTime = 0.35;    // s, R2H: T_on, least duration of the partner's taking
                                     // action (load off the robot or a pull) when Eq. 16 fires
  double pivotMinDuration = 1.0;     // s, R2H Init pivoting (≈ 3 time constants of Eq. 13)
  // sensing
  double forceNoise = 0.2;         // N, fingertip force error (for the ν_w − ν_s check)
  double guardFilterTime = 0.025;  // s, low-pass of f_z^w and f_pull read by the guards
  double noiseWindow = 0.2;        // s, T_n: a run's first fresh samples, for the noise estimate
  double noiseMargin = 3.0;        // k_n: ψ_p and (ν_w − ν_s)·|f_z,i^w| must exceed k_n·σ_g
                                   // (σ_g the guard signals' noise; 0: not checked)
};

struct ParameterBinding {
  std::string_view key;
  double ControlParameters::*member;
};

// One binding per schema key, in schema order.
std::span<const ParameterBinding> parameterBindings();
const ParameterBinding* findParameterBinding(std::string_view key);

GripControllerParameters gripControllerParameters(const ControlParameters& p);
SlipObserverParameters slipObserverParameters(const ControlParameters& p);
// The estimator's parameters for one fingertip–object pair (μ, δ, β_a and, where the database
// has one, the constant σ1 at c̃ = 0 — 0 for Eq. 11 — from the object database).
GraspEstimatorParameters graspEstimatorParameters(const ControlParameters& p, double mu,
                                                  double delta, double viscousPerArea,
                                                  double sigma1, double fingerOffset);

// (ν_w − ν_s)·|f_z,i^w|: the hysteresis of Eqs. 14–15 for an object of this weight (N); it must
// exceed the force noise (docs/method.md §6).
double sharingHysteresis(const ControlParameters& p, double objectWeight);

}  // namespace handover::core
