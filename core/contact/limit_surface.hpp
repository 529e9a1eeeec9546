// The soft-finger limit surface (LS) of docs/method.md §1 and Eq. 8: normalised curves f̃_LS(c̃),
// τ̃_LS(c̃) tabulated once, the centre of rotation (CoR) from a measured load, and the per-contact
// quantities the controller and the slip observer use (f_nLS, f_tLS, τ_nLS, g, y, σ1).
#pragma once

#include <cstdint>
#include <vector>

#include "core/contact/pressure_distribution.hpp"

namespace handover::core {

// Normalised LS curves for one pressure exponent k, tabulated at construction (a few tens of
// milliseconds) and evaluated by interpolation, so the tick never integrates. Immutable after
// construction and safe to share between threads.
class LimitSurfaceCurves {
 public:
  static constexpr double kMaxCor = 100.0;  // |c̃| is clamped to this (docs/method.md §1)

  explicit LimitSurfaceCurves(double pressureExponent = 4.0);

  const PressureConstants& constants() const { return constants_; }
  double xi() const { return constants_.xi; }  // ξ of Eq. 8

  // f̃_LS(c̃): odd, 0 at c̃ = 0, → −1 as c̃ → +∞. Arguments beyond ±kMaxCor use the clamp.
  double normalisedForce(double cor) const;
  // τ̃_LS(c̃): even, 1 at c̃ = 0, decays to 0.
  double normalisedTorque(double cor) const;
  // σ_LS(c̃) = |f̃_LS|^(γ+1) / τ̃_LS for c̃ ≥ 0: increasing from 0.
  double sigma(double cor, double gamma) const;
  // The c̃ ∈ [0, kMaxCor] with σ_LS(c̃) = sigma: a table bisection for the bracket, then a
  // safeguarded Newton iteration on the interpolated curve. sigma ≤ 0 → 0; beyond the table →
  // kMaxCor.
  double solveCorMagnitude(double sigma, double gamma) const;

  // Table access for tests and plots.
  int nodeCount() const { return static_cast<int>(force_.size()); }
  double nodeCor(int index) const;

 private:
  struct Interpolation {
    int index;
    double fraction;
  };
  Interpolation locate(double corMagnitude) const;
  double logSigmaAtNode(int index, double gamma) const;

  PressureConstants constants_;
  double gridStep_ = 0.0;          // step in s = ln(1 + c̃/kGridScale)
  std::vector<double> force_;      // |f̃_LS| at the nodes
  std::vector<double> torque_;     // τ̃_LS at the nodes
  std::vector<double> logForce_;   // ln|f̃_LS| (−∞ at node 0)
  std::vector<double> logTorque_;  // ln τ̃_LS
};

// Friction parameters of one fingertip–object pair (Table 1) and the contact threshold.
struct ContactFriction {
  double mu = 0.85;                // μ, dry friction coefficient (Eq. 8)
  double delta = 1.83e-3;          // δ, contact radius scale ρ = δ·f_n^γ (m·N^−γ)
  double gamma = 0.254;            // γ, contact radius exponent
  double viscousPerArea = 3.47e8;  // β_a, viscous friction per unit area (Eq. 11)
  double contactThreshold = 0.03;  // below this normal force (N) the finger is not in contact
  // σ1 at c̃ = 0 as one constant per fingertip (N·m·s/rad, docs/method.md §9.1: the authors'
  // released observer runs it as a constant), with Eq. 11's CoR factor: σ1 = σ1,0·(1 + 2c̃²) (ours);
  // 0: σ1 from Eq. 11 with β_a.
  double viscousCoefficient = 0.0;
};

// What one fingertip measures, reduced to the contact plane.
struct ContactLoad {
  double normalForce = 0.0;      // f_n ≥ 0 (N)
  double tangentialForce = 0.0;  // f_t ≥ 0, magnitude of the tangential load (N)
  double torsion = 0.0;          // τ_n, signed torsional moment about the contact normal (N·m)
};

enum class ContactStatus : std::uint8_t {
  Loaded,        // in contact with a load: every field below is computed
  NoLoad,        // in contact, f_t = τ = 0: CoR undefined (previous kept), f_nLS = 0, y = 0
  NoContact,     // f_n below the contact threshold (or negative: noise): contributes nothing
  InvalidInput,  // non-finite input or negative f_t: fields zero, CoR kept; callers must hold
};

// The LS state of one contact for one measured load (docs/method.md §1, Eqs. 8–11). Documented
// results: NoLoad, NoContact and InvalidInput set every force/torque field to 0 and keep the
// previous c̃.
struct ContactLimitSurface {
  ContactStatus status = ContactStatus::NoContact;
  double cor = 0.0;                  // c̃, signed CoR distance normalised by ρ, |c̃| ≤ 100
  double corDistance = 0.0;          // c = c̃·ρ (m)
  double contactRadius = 0.0;        // ρ = δ·f_n^γ (m)
  double maxTangentialForce = 0.0;   // f_tmax = μ·f_n (Eq. 8)
  double maxTorsion = 0.0;           // τ_nmax = μ·ξ·δ·f_n^(γ+1) (Eq. 8)
  double limitForce = 0.0;           // f_tLS = f̃_LS(c̃)·μ·f_n
  double limitTorque = 0.0;          // τ_nLS = τ̃_LS(c̃)·τ_nmax
  double minGripForce = 0.0;         // f_nLS, the f_n that puts the load on the LS
  double freePivotForce = 0.0;       // f_t/μ (Coulomb only, Eq. 13's target)
  double frictionTorqueBound = 0.0;  // g = |c·f_tLS| + |τ_nLS| (Eq. 9), not floored here
  double generalizedTorque = 0.0;    // y = τ_n − c·f_t (Eq. 10)
  double viscousCoefficient = 0.0;  // σ1 = π·ρ⁴·β_a·(c̃² + 1/2) (Eq. 11), or σ1,0·(1 + 2c̃²)
  bool inside = true;               // f̃² + τ̃² ≤ f̃_LS² + τ̃_LS²
};

// Evaluates the LS of one contact. previousCor is kept when the CoR is undefined. Never throws,
// never allocates.
ContactLimitSurface evaluateContact(const LimitSurfaceCurves& curves,
                                    const ContactFriction& friction, const ContactLoad& load,
                                    double previousCor);

}  // namespace handover::core
