// Constants of the axisymmetric soft-finger pressure p(r) = p0·(1 − (r/ρ)^k)^(1/k) (docs/method.md
// §1) and the numerical quadrature over the contact disc that the limit-surface curves are built
// from.
#pragma once

namespace handover::core {

// Ξ_k, ν_k and ξ = 2·Ξ_k·ν_k of docs/method.md §1 (ξ is the ξ of Eq. 8).
struct PressureConstants {
  double exponent = 4.0;    // k
  double forceScale = 0.0;  // Ξ_k = (3/2)·k·Γ(3/k) / (Γ(1/k)·Γ(2/k))
  double torqueScale = 0.0;  // ν_k = Γ(3/k)·Γ(1/k+1) / (k·Γ(3/k+1/k+1)) = ∫₀¹ r²·p̂(r) dr
  double xi = 0.0;           // ξ = 2·Ξ_k·ν_k: k=2 → 0.5890, k=4 → 0.6354, k→∞ → 2/3
};

// Closed-form constants from the Gamma function. Throws std::invalid_argument unless k is finite
// and in [1, 1e4] (larger k is numerically the uniform pressure, k → ∞).
PressureConstants pressureConstants(double exponent);

// Normalised pressure p̂(r) = (1 − r^k)^(1/k) on r ∈ [0, 1]; 0 outside.
double normalisedPressure(double radius, double exponent);

// The two normalised limit-surface integrals of docs/method.md §1 for one CoR distance c̃ ≥ 0, by
// quadrature:
//   f̃_LS(c̃) = (Ξ_k/π) ∬ (r·cosθ − c̃)/D · r·p̂(r) dθ dr
//   τ̃_LS(c̃) = 1/(2π·ν_k) ∬ (r − c̃·cosθ)/D · r²·p̂(r) dθ dr
// The θ integral is done in closed form with complete elliptic integrals, the r integral with
// tanh-sinh quadrature split at r = c̃ (where the integrand has its only singularity).
struct NormalisedLimitLoad {
  double force = 0.0;   // f̃_LS
  double torque = 0.0;  // τ̃_LS
};
NormalisedLimitLoad integrateNormalisedLimitLoad(double corDistance,
                                                 const PressureConstants& constants);

// ∫₀¹ r·p̂(r) dr and ∫₀¹ r²·p̂(r) dr by the same quadrature (they equal 1/(2·Ξ_k) and ν_k):
// used by tests to check the quadrature against the closed forms.
double integratePressureMoment(int power, double exponent);

// Complete elliptic integrals K(m) and E(m) of modulus m ∈ [0, 1) by the arithmetic-geometric
// mean (fast and accurate to rounding; cross-checked against std::comp_ellint_1/2 in the tests).
struct CompleteEllipticIntegrals {
  double first = 0.0;   // K
  double second = 0.0;  // E
};
CompleteEllipticIntegrals completeEllipticIntegrals(double modulus);

}  // namespace handover::core
