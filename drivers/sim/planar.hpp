// The simulated world's names for the handover plane's geometry (core/geometry/planar.hpp).
#pragma once

#include "core/geometry/planar.hpp"

namespace handover::drivers::sim {

using core::cross2;
using core::kGravity;
using core::perpendicular;
using core::PlanarPose;
using core::PlanarTwist;
using core::rotation2;
using core::Vector2;
using core::worldFromPlane;
using core::worldPose;

}  // namespace handover::drivers::sim
