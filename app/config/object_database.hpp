// The object database resources/objects.json (paper Table 1): friction per robot's fingertips
// for the controller, and mass, size and centre of gravity for the simulation only.
#pragma once

#include <QString>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "app/config/json_fields.hpp"

namespace handover::app {

struct ObjectFriction {
  std::string robot;            // "iiwa", "sia5f": whose fingertips
  double mu = 0.0;              // μ (Eq. 8)
  double viscousPerArea = 0.0;  // β_a (Eq. 11, N·s/m³)
  double delta = 0.0;           // δ (m·N^−γ)
  double sigma1 = 0.0;  // σ1 at c̃ = 0 (N·m·s/rad, docs/method.md §9.1, × (1 + 2c̃²)); 0: Eq. 11
};

struct ObjectSpec {
  std::string id;
  std::string name;
  std::string shape;                   // "box" or "cylinder"
  double mass = 0.0;                   // kg (simulation only)
  std::array<double, 3> size{};        // m, extents along the object's x, y, z (z: grasp axis)
  std::array<double, 2> graspToCog{};  // m, CoG from the default grasp point (simulation only)
  std::vector<ObjectFriction> friction;

  const ObjectFriction* frictionFor(std::string_view robot) const;
};

class ObjectDatabase {
 public:
  static constexpr int kVersion = 1;

  // Throws ConfigError naming the file, the key path, the value and the allowed range.
  static ObjectDatabase load(const QString& path);

  const std::vector<ObjectSpec>& objects() const { return objects_; }
  const ObjectSpec* find(std::string_view id) const;

 private:
  std::vector<ObjectSpec> objects_;
};

}  // namespace handover::app
