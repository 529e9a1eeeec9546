// The transition guards of the handover state machines (paper §3, docs/method.md §5), one free
// function per condition, named after what it detects. Every guard is false when any argument is
// NaN or ±∞, so a corrupt sample can never fire a transition.
#pragma once

namespace handover::core::fsm {

// Eq. 14: f_z^w > ν_s·f_z,i^w, 0 < ν_s < 1 — the partner carries part of the weight. Both forces
// are negative while the robot holds the weight.
bool loadSharingStarted(double verticalForce, double initialVerticalForce, double shareRatio);

// Eq. 15: f_z^w < ν_w·f_z,i^w, ν_s < ν_w < 1 — the weight is back on the robot (partner withdrew).
bool loadSharingWithdrawn(double verticalForce, double initialVerticalForce, double withdrawRatio);

// Eq. 16: f_z^w > ψ_z ∨ f_pull > ψ_p — the partner lifts the object or pulls it out.
bool releaseCueDetected(double verticalForce, double pullForce, double liftThreshold,
                        double pullThreshold);

// The R2H partner's taking action (ours, beside Eq. 16): the robot's load is under half of the load
// at which sharing starts, f_z^w > ½·ν_s·f_z,i^w (the partner carries most of the weight), or the
// pull exceeds ψ_p/2. The release needs it to have lasted a while (fsm.release_onset_time).
bool partnerTakingAction(double verticalForce, double initialVerticalForce, double pullForce,
                         double shareRatio, double pullThreshold);

// Eq. 17: f_pull,g > ψ_p — the giver feels the receiver's backward-and-forward cue.
bool giverPullCueDetected(double pullForce, double pullThreshold);

// Eq. 18: |ϑ_g| > ψ_ϑ, ϑ_g = ∫ω_g dt with the virtual (κ·μ) observer — the giver foresees slip.
bool virtualSlipExceeded(double virtualAngle, double virtualAngleThreshold);

// Ours (docs/method.md §9.4): the giver's measured load, translation included, is outside its
// contracted (κ·μ) LS while the grip is still above f_n,min — the slip Eq. 18 foresees from a
// twist, foreseen for a load that is mostly a force. Below f_n,min the grip is letting go anyway.
bool giverLoadOutsideContractedLs(bool insideContractedLs, double gripForce, double minGripForce);

// Eq. 19: f_pull,r < −ψ_p — the receiver feels the giver's forward-and-back (abort) cue.
bool receiverAbortCueDetected(double pullForce, double pullThreshold);

// Eq. 20: f_pull,r ≥ −ψ_p ∧ |ω_r| > ψ_ω — the full load arrived on the receiver.
bool fullLoadArrived(double pullForce, double slipVelocity, double pullThreshold,
                     double slipVelocityThreshold);

// "grasp reached" (paper §3.1, docs/method.md §4): the Eq. 5 trajectory ended and ‖e‖ < ε_v.
bool graspPoseReached(bool trajectoryEnded, double servoErrorNorm, double servoTolerance);

// "contact at min grip force" (paper §3.1): both fingers touch and f_n ≥ the contact force, which
// is r_c·f_n,min (motion.contact_force_ratio): under what the closing commands, so that a grip
// settled at f_n,min fires it however its measurement's noise falls.
bool graspContactEstablished(int contacts, double gripForce, double contactForce);
// r_c·f_n,min, the force graspContactEstablished compares with.
double graspContactForce(double contactForceRatio, double minGripForce);

// "grip released": the measured grip force is below the contact threshold or the reference has
// reached 0 (R2H Release, R2R giver Release).
bool gripReleased(double gripForce, double gripForceReference, double contactThreshold);

// "load stable" (one tick of it): |ω| < ψ_ω. The machines require it for a settle time.
bool slipQuiet(double slipVelocity, double slipVelocityThreshold);

}  // namespace handover::core::fsm
