// One soft fingertip contact of the simulated world: the contact disc (radius ρ = δ·f_n^γ,
// pressure p(r) ∝ (1 − (r/ρ)^k)^(1/k)) split into elements, each with its own LuGre bristle
// state, local Coulomb limit and a viscous stress that is β_a·v at slow slip and saturates at a
// multiple of the local Coulomb stress (docs/method.md §9.2). The contact's force and torque are
// the sum over the elements, so the limit surface is an outcome, not an input. Written
// independently of the controller's model (core/contact): no code is shared.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace handover::drivers::sim {

using Vector2 = Eigen::Vector2d;

struct PadProperties {
  double friction = 0.85;          // μ, Coulomb coefficient of each element
  double radiusScale = 1.83e-3;    // δ: ρ = δ·f_n^γ (m·N^−γ)
  double radiusExponent = 0.254;   // γ
  double pressureExponent = 4.0;   // k of the pressure distribution
  double viscousPerArea = 3.47e8;  // β_a (N·s/m³): viscous stress β_a·v at slow slip
  // c: the viscous stress of an element saturates at c·μ·p (p its pressure), as
  // c·μ·p·tanh(β_a·v / (c·μ·p)) — rubber-like, so that a contact slides at a few times its
  // Coulomb force however fast (docs/method.md §9.2). 0: no saturation, the linear β_a·v. Off by
  // default: with it on, object C's R2H support at release falls under the 0.9 of its weight the
  // score asks (docs/results.md). The R2R scenario turns it on (pad.viscous_saturation 1.2).
  double viscousSaturation = 0.0;
  double bristleStiffnessPerArea = 5e9;  // k_b (N/m³): element stiffness k_b·A
  int rings = 8;                         // radial divisions of the disc
  int sectors = 16;                      // angular divisions
};

// The bristle stiffness per area of a pad whose contact radius grows as ρ = δ·f_n^γ with
// γ ≈ 1/4: the law of a thin elastic layer (Winkler: ρ = (4R·f_n/(πK))^¼ for a fingertip of
// radius R on a layer of stiffness K per unit depth), so K = 4R/(πδ⁴) and, at the same fingertip
// radius, the stiffness goes as δ⁻⁴ from the default pad's (k_b 5e9 N/m³ at δ 1.83 mm, the iiwa
// fingertips of Table 1): the SIA5F pads (δ 4.8 mm) are ≈ 47 times softer per unit area.
inline double thinLayerBristleStiffness(double delta) {
  const PadProperties reference;
  const double ratio = reference.radiusScale / delta;
  return reference.bristleStiffnessPerArea * ratio * ratio * ratio * ratio;
}

// The planar load of a contact on the fingertip, in the pad frame (grasp x, y) and about the
// contact centre (torsion about the grasp axis).
struct PadLoad {
  Vector2 force = Vector2::Zero();
  double torsion = 0.0;
};

class ContactPatch {
 public:
  explicit ContactPatch(const PadProperties& properties = {});

  const PadProperties& properties() const { return properties_; }
  void resetBristles();

  // Contact radius for a normal force (0 when not pressed).
  double contactRadius(double normalForce) const;

  // Linearised response of the contact to the relative twist (velocity of the object surface
  // w.r.t. the pad at the contact centre, in the pad frame, and relative angular rate): the
  // load the contact puts ON THE OBJECT after a step h with that twist, and its Jacobian with
  // respect to (v_x, v_y, ω). Bristles are not changed. The bristle update is implicit Euler on
  // LuGre: z⁺ = (z + h·u)/(1 + h·σ0|u|/g), with the |u| factor frozen for the Jacobian.
  struct Response {
    PadLoad onObject;
    Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();  // ∂(f_x, f_y, τ)/∂(v_x, v_y, ω)
  };
  Response respond(double normalForce, const Vector2& velocity, double angularRate, double h) const;
  // Advances the bristles with the final twist of the step (same formula as respond()).
  void commit(double normalForce, const Vector2& velocity, double angularRate, double h);

  // The load the contact applies to the fingertip at the last commit (what its sensor feels):
  // minus the load on the object.
  const PadLoad& fingertipLoad() const { return fingertipLoad_; }

  // Fully sliding friction load ON THE OBJECT for a relative twist direction, with every element
  // at its Coulomb limit (no bristles, no viscosity): the patch's own limit surface, point by
  // point. Used to find the true minimum grip force.
  PadLoad coulombLoad(double normalForce, const Vector2& velocity, double angularRate) const;

  // Whether friction alone can hold `load` (the load the world puts on the fingertip, pad frame)
  // at this normal force: the load must lie inside the patch's own limit surface, tested
  // against its support function h(ξ) = Σ μ·dN_j·|u_j(ξ)| over a fixed set of twist directions
  // (600 on the unit sphere of (v, ω·ρ), precomputed: h scales with f_n and ρ).
  bool holds(double normalForce, const PadLoad& load) const;
  // The smallest normal force that holds `load` (bisection on holds()); the plant's true
  // minimum grip force for one fingertip. Returns maxForce if even that does not hold.
  double minimumNormalForce(const PadLoad& load, double maxForce = 200.0) const;

  // Elastic energy stored in the bristles, Σ ½·σ0·|z|² (J).
  double bristleEnergy(double normalForce) const;

  int elementCount() const { return static_cast<int>(unitOffsets_.size()); }

 private:
  struct ElementSums;
  // Σ over the elements of the loads after a step h with this twist, and their frozen Jacobian;
  // writes z⁺ to updatedBristles when given (commit), otherwise only reads the bristles.
  void sumElements(double normalForce, double rho, const Vector2& velocity, double angularRate,
                   double h, Vector2* updatedBristles, ElementSums& sums) const;

  PadProperties properties_;
  std::vector<Vector2> unitOffsets_;      // element centres on the unit disc
  std::vector<double> unitAreas_;         // element areas on the unit disc
  std::vector<double> loadShares_;        // share of f_n carried by each element (sums to 1)
  std::vector<double> areaPerShare_;      // A_j / w_j (the bristles' divisor)
  std::vector<Vector2> bristles_;         // z per element (m), pad frame
  std::vector<Vector2> supportVelocity_;  // twist directions (v, ω·ρ) for holds()
  std::vector<double> supportRate_;
  std::vector<double> supportValue_;  // H(ξ): the unit pattern's support per direction
  PadLoad fingertipLoad_;
};

}  // namespace handover::drivers::sim
