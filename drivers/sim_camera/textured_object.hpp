// A convex box with one procedural texture per face, for the simulated RGB-D camera; one variant
// has two faces of near-identical texture so that keypoint mismatches occur (paper Figure 2).
#pragma once

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace handover::drivers {

struct TexturedFace {
  std::string name;
  // Object frame, m: top-left, top-right, bottom-right, bottom-left of the texture (the order
  // vpImageSimulator expects); a rectangle on the surface of a convex object centred on 0.
  std::array<Eigen::Vector3d, 4> corners;
  vpImage<vpRGBa> texture;

  Eigen::Vector3d normal() const;  // outwards
};

struct TexturedObject {
  std::string id;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box extents along x, y, z, m
  std::vector<TexturedFace> faces;
};

// Box centred on the object origin with six independent textures.
TexturedObject makeTexturedBox(const std::string& id, const Eigen::Vector3d& size,
                               std::uint32_t seed);
// Same box, but the +x face carries a near-identical copy of part of the +z (front) texture.
TexturedObject makeTwinFaceBox(const std::string& id, const Eigen::Vector3d& size,
                               std::uint32_t seed);

}  // namespace handover::drivers
