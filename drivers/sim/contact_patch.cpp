// Distributed LuGre soft contact: element geometry, implicit bristle update, Coulomb sweep.
#include "drivers/sim/contact_patch.hpp"

#include <cmath>
#include <numbers>

namespace handover::drivers::sim {
namespace {

// ⊥a = (−a_y, a_x): velocity of point a under a unit rotation.
Vector2 perpendicular(const Vector2& a) {
  return {-a.y(), a.x()};
}
double cross(const Vector2& a, const Vector2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// One element's viscous stress law, φ(u) = −c·g·tanh(β·A·|u| / (c·g))·û (g its Coulomb force,
// c the saturation), as its secant s: φ = −s·u. At slow slip s = β·A; c ≤ 0 is the linear law.
// The Newton step of the plant linearises with the secant, as it does the bristles with their
// divisor frozen: with the exact tangent (≈ 0 along û once saturated) next to the frozen
// bristles the iteration did not converge and fed energy into a spinning object.
double viscousSecant(double damping, double coulomb, double saturation, double speed) {
  if (!(saturation > 0.0) || !(coulomb > 0.0)) return damping;
  const double limit = saturation * coulomb;
  const double x = damping * speed / limit;
  if (x < 1e-6) return damping;
  return limit * std::tanh(x) / speed;
}

}  // namespace

ContactPatch::ContactPatch(const PadProperties& properties) : properties_(properties) {
  const int rings = std::max(properties.rings, 1);
  const int sectors = std::max(properties.sectors, 4);
  double totalWeight = 0.0;
  for (int ring = 0; ring < rings; ++ring) {
    const double inner = static_cast<double>(ring) / rings;
    const double outer = static_cast<double>(ring + 1) / rings;
    const double radius = 0.5 * (inner + outer);
    const double area = std::numbers::pi * (outer * outer - inner * inner) / sectors;
    // Mean of p̂(r) = (1 − r^k)^(1/k) over the ring, by a few sub-samples in r (the pressure falls
    // steeply at the rim); offsets stagger from ring to ring to avoid radial alignment.
    double pressure = 0.0;
    constexpr int kSubSamples = 8;
    double weight = 0.0;
    for (int s = 0; s < kSubSamples; ++s) {
      const double r = inner + (outer - inner) * (s + 0.5) / kSubSamples;
      pressure += r * std::pow(std::max(0.0, 1.0 - std::pow(r, properties.pressureExponent)),
                               1.0 / properties.pressureExponent);
      weight += r;
    }
    pressure /= weight;
    for (int sector = 0; sector < sectors; ++sector) {
      const double angle = 2.0 * std::numbers::pi * (sector + 0.5 * (ring % 2)) / sectors;
      unitOffsets_.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
      unitAreas_.push_back(area);
      loadShares_.push_back(pressure * area);
      totalWeight += pressure * area;
    }
  }
  for (double& share : loadShares_) share /= totalWeight;
  bristles_.assign(unitOffsets_.size(), Vector2::Zero());
  // Unit support of the element pattern, H(ξ) = Σ w_j·|v + (ω·ρ)·⊥r̂_j|, for twist directions
  // ξ = (v, ω·ρ) on a Fibonacci lattice of the unit sphere plus the two pure rotations.
  constexpr int kDirections = 600;
  for (int i = -1; i <= kDirections; ++i) {
    Vector2 velocity;
    double rate;
    if (i < 0 || i == kDirections) {
      velocity.setZero();
      rate = (i < 0) ? 1.0 : -1.0;
    } else {
      const double z = 1.0 - (2.0 * i + 1.0) / kDirections;
      const double radius = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = i * std::numbers::pi * (3.0 - std::sqrt(5.0));
      velocity = Vector2(radius * std::cos(phi), radius * std::sin(phi));
      rate = z;
    }
    double support = 0.0;
    for (std::size_t j = 0; j < unitOffsets_.size(); ++j) {
      support += loadShares_[j] *
                 (velocity + rate * Vector2(-unitOffsets_[j].y(), unitOffsets_[j].x())).norm();
    }
    supportVelocity_.push_back(velocity);
    supportRate_.push_back(rate);
    supportValue_.push_back(support);
  }
}

void ContactPatch::resetBristles() {
  for (Vector2& z : bristles_) z.setZero();
  fingertipLoad_ = PadLoad{};
}

double ContactPatch::contactRadius(double normalForce) const {
  if (!(normalForce > 0.0)) return 0.0;
  return properties_.radiusScale * std::pow(normalForce, properties_.radiusExponent);
}

// In plain numbers rather than Eigen's 2-vectors and 2 × 3 blocks: this loop is where the
// end-to-end tests spend their time, and in the sanitized test build Eigen's expression machinery
// cost several times the arithmetic. Every sum and product is the one of the vector form, in the
// same order (a 2-vector norm is √(x² + y²), like Eigen's), so the response is the same to the
// bit.
ContactPatch::Response ContactPatch::respond(double normalForce, const Vector2& velocity,
                                             double angularRate, double h) const {
  Response response;
  const double rho = contactRadius(normalForce);
  if (rho <= 0.0) return response;
  const double rho2 = rho * rho;
  const double vx = velocity.x(), vy = velocity.y();
  double forceX = 0.0, forceY = 0.0, torsion = 0.0;
  double jacobian[3][3] = {};  // ∂(f_x, f_y, τ)/∂(v_x, v_y, ω)
  for (std::size_t j = 0; j < unitOffsets_.size(); ++j) {
    const double ox = rho * unitOffsets_[j].x(), oy = rho * unitOffsets_[j].y();
    const double lx = -oy, ly = ox;                                       // ⊥offset
    const double ux = vx + angularRate * lx, uy = vy + angularRate * ly;  // surface w.r.t. pad
    const double area = unitAreas_[j] * rho2;
    const double stiffness = properties_.bristleStiffnessPerArea * area;         // σ0 of element
    const double coulomb = properties_.friction * normalForce * loadShares_[j];  // g of element
    const double damping = properties_.viscousPerArea * area;
    const double speed = std::sqrt(ux * ux + uy * uy);
    const double divisor = 1.0 + h * stiffness * speed / coulomb;
    const double zx = (bristles_[j].x() + h * ux) / divisor;
    const double zy = (bristles_[j].y() + h * uy) / divisor;
    const double viscous = viscousSecant(damping, coulomb, properties_.viscousSaturation, speed);
    const double fx = -(stiffness * zx + viscous * ux);  // on the object
    const double fy = -(stiffness * zy + viscous * uy);
    forceX += fx;
    forceY += fy;
    torsion += ox * fy - oy * fx;
    // ∂force/∂u with the divisor and the viscous secant frozen: −(σ0·h/divisor + s)·I;
    // u = v + ω·⊥r.
    const double gain = stiffness * h / divisor + viscous;
    const double du[2][3] = {{1.0, 0.0, lx}, {0.0, 1.0, ly}};
    for (int k = 0; k < 3; ++k) {
      const double d0 = -gain * du[0][k], d1 = -gain * du[1][k];
      jacobian[0][k] += d0;
      jacobian[1][k] += d1;
      jacobian[2][k] += ox * d1 - oy * d0;
    }
  }
  response.onObject.force = Vector2(forceX, forceY);
  response.onObject.torsion = torsion;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) response.jacobian(r, k) = jacobian[r][k];
  }
  return response;
}

void ContactPatch::commit(double normalForce, const Vector2& velocity, double angularRate,
                          double h) {
  fingertipLoad_ = PadLoad{};
  const double rho = contactRadius(normalForce);
  if (rho <= 0.0) {
    resetBristles();  // out of contact: the bristles relax
    return;
  }
  const double rho2 = rho * rho;
  for (std::size_t j = 0; j < unitOffsets_.size(); ++j) {
    const Vector2 offset = rho * unitOffsets_[j];
    const Vector2 u = velocity + angularRate * perpendicular(offset);
    const double area = unitAreas_[j] * rho2;
    const double stiffness = properties_.bristleStiffnessPerArea * area;
    const double coulomb = properties_.friction * normalForce * loadShares_[j];
    const double damping = properties_.viscousPerArea * area;
    const double speed = u.norm();
    const double divisor = 1.0 + h * stiffness * speed / coulomb;
    bristles_[j] = (bristles_[j] + h * u) / divisor;
    const double viscous = viscousSecant(damping, coulomb, properties_.viscousSaturation, speed);
    const Vector2 onFinger = stiffness * bristles_[j] + viscous * u;
    fingertipLoad_.force += onFinger;
    fingertipLoad_.torsion += cross(offset, onFinger);
  }
}

bool ContactPatch::holds(double normalForce, const PadLoad& load) const {
  const double rho = contactRadius(normalForce);
  if (rho <= 0.0) return load.force.squaredNorm() == 0.0 && load.torsion == 0.0;
  // L·ξ ≤ h(ξ) for every twist direction ξ = (v, ω·ρ): h scales as μ·f_n times the unit
  // support H(ξ) of the element pattern (precomputed), because the pattern scales with ρ.
  const double scale = properties_.friction * normalForce;
  for (std::size_t i = 0; i < supportVelocity_.size(); ++i) {
    const double power = load.force.dot(supportVelocity_[i]) + load.torsion * supportRate_[i] / rho;
    if (power > scale * supportValue_[i]) return false;
  }
  return true;
}

double ContactPatch::minimumNormalForce(const PadLoad& load, double maxForce) const {
  if (!holds(maxForce, load)) return maxForce;
  double lo = 0.0;
  double hi = maxForce;
  while (hi - lo > 1e-4 * hi) {
    const double mid = 0.5 * (lo + hi);
    if (holds(mid, load)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return hi;
}

double ContactPatch::bristleEnergy(double normalForce) const {
  const double rho = contactRadius(normalForce);
  double energy = 0.0;
  for (std::size_t j = 0; j < bristles_.size(); ++j) {
    energy += 0.5 * properties_.bristleStiffnessPerArea * unitAreas_[j] * rho * rho *
              bristles_[j].squaredNorm();
  }
  return energy;
}

PadLoad ContactPatch::coulombLoad(double normalForce, const Vector2& velocity,
                                  double angularRate) const {
  PadLoad load;
  const double rho = contactRadius(normalForce);
  if (rho <= 0.0) return load;
  for (std::size_t j = 0; j < unitOffsets_.size(); ++j) {
    const Vector2 offset = rho * unitOffsets_[j];
    const Vector2 u = velocity + angularRate * perpendicular(offset);
    const double speed = u.norm();
    if (speed <= 0.0) continue;
    const Vector2 force = -properties_.friction * normalForce * loadShares_[j] * u / speed;
    load.force += force;
    load.torsion += cross(offset, force);
  }
  return load;
}

}  // namespace handover::drivers::sim
