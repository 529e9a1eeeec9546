// The grip-force controller of paper §2.2 and docs/method.md §3: slipping avoidance (Eq. 12, static
// and dynamic), pivoting (Eq. 13), the R2R release ramp, controlled sliding and holding. It turns
// the state machine's grip directive and the tick's estimates into a grip-force reference.
#pragma once

#include <cstdint>

namespace handover::core {

enum class GripMode : std::uint8_t {
  Hold,  // keep the object (the safe reaction to any fault): the reference never falls below the
         // one held when the hold began; with a valid estimate of a grasp (both fingers touch)
         // that is not being released, slip avoidance stays on (Eq. 12 dynamic) on top of it;
         // with an invalid estimate, or nothing held (reference 0), the reference is frozen
         // (docs/safety.md)
  SlippingAvoidanceStatic,   // f_n = f_nLS (Eq. 12 with f_nd = 0)
  SlippingAvoidanceDynamic,  // f_n = f_nLS + |K_p·ω + I(ω)| (Eq. 12)
  Pivoting,                  // f_n → f_t/μ through the first-order filter of Eq. 13
  ReleaseRamp,  // reference ramps to 0 at the release rate (R2R giver, docs/method.md §3), from at
                // most GripDirective::fixedForce when that is > 0 (f_n,i: the grip, not a reference
                // that a slip spike has just raised)
  ControlledSliding,  // hold the sliding force while the arm slides the fingers (R2R Regrasp)
  FixedForce,         // go to a given force (closing, R2R giver back to f_n,i); with a valid
                      // estimate of a grasp never below f_nLS (a force of 0 stays 0)
  Open,               // open the gripper: reference 0 (R2H Release); only a state machine asks
};

const char* gripModeName(GripMode mode);

struct GripDirective {
  GripMode mode = GripMode::Hold;
  double fixedForce = 0.0;  // N, for FixedForce; for ReleaseRamp the most it starts from
  double floor = 0.0;       // N, for SlippingAvoidanceDynamic: the reference is at least this
};

struct GripControllerParameters {
  double proportionalGain = 13.0;     // K_p (Eq. 12 dynamic action)
  double integralGain = 50.0;         // K_i of I(s) = K_i/(s + K_i/K_dc)
  double integratorDcGain = 35.0;     // K_dc
  double minForce = 0.5;              // lower bound while SA is active (N)
  double maxForce = 20.0;             // gripper limit (N)
  double pivotFilterAt500Hz = 0.006;  // α of Eq. 13 at 500 Hz (time constant 0.33 s)
  double releaseRate = 0.3;           // N/s
  double slidingForce = 1.0;          // N, controlled sliding
  double relaxTime = 0.0;             // s, τ_relax (ours, 0 = off): SA dynamic falls this slowly
};

// The tick's estimates the controller needs.
struct GripControlInput {
  double minGripForce = 0.0;    // f_nLS of the grasp (sum over fingers, with margin m_s)
  double slipVelocity = 0.0;    // ω from the observer
  double freePivotForce = 0.0;  // f_t/μ of the grasp
  bool valid = false;           // false: an estimate was stale, non-finite or untrusted → hold,
                                // reference frozen
  bool grasping = false;        // both fingers touch the object: the load floors Hold and
                                // FixedForce (the grip never lags the load)
};

// A grip mode that lets the object go (R2H Release, the R2R release ramp): a Hold after it
// freezes the reference instead of gripping again.
bool gripModeReleases(GripMode mode);
// A grip mode that lets the object turn or slide in the fingers on purpose (pivoting, the
// regrasp slide): its reference is below f_nLS by design.
bool gripModeSlipsOnPurpose(GripMode mode);

struct GripCommand {
  double forceReference = 0.0;     // f_n reference: the sum of the two fingers' normal forces (N)
  double dynamicForce = 0.0;       // f_nd (N)
  GripMode mode = GripMode::Hold;  // the mode actually applied (Hold when the input was invalid)
  bool saturated = false;          // clamped at the upper bound
  bool open = false;               // the gripper is to open (only in Open mode)
};

// Pivot filter coefficient for a loop period h that keeps the 500 Hz time constant:
// α(h) = 1 − (1 − α₅₀₀)^(h / 2 ms).
double pivotFilterCoefficient(double alphaAt500Hz, double period);

class GripController {
 public:
  explicit GripController(GripControllerParameters parameters = {}) : parameters_(parameters) {}

  void setParameters(const GripControllerParameters& parameters) { parameters_ = parameters; }
  const GripControllerParameters& parameters() const { return parameters_; }

  // Start from a known reference (e.g. the force measured at the first contact).
  void reset(double initialForce = 0.0);
  GripCommand step(const GripDirective& directive, const GripControlInput& input, double period);

  double forceReference() const { return reference_; }
  double integratorState() const { return integrator_; }
  // The last mode other than Hold that was applied (what a Hold holds).
  GripMode heldMode() const { return previousMode_; }

 private:
  double clampActive(double force, bool& saturated) const;
  // f_nLS + f_nd of Eq. 12 (dynamic), stepping the integrator I(ω) with anti-windup.
  double slipAvoidanceTarget(const GripControlInput& input, double period, GripCommand& command);

  GripControllerParameters parameters_;
  double reference_ = 0.0;
  double integrator_ = 0.0;                 // state of I(ω)
  GripMode previousMode_ = GripMode::Hold;  // the last mode applied other than Hold
  bool holding_ = false;                    // the last step applied Hold
  double heldReference_ = 0.0;              // N, the reference when the current Hold began
};

}  // namespace handover::core
