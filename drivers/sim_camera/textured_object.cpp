// Geometry and textures of the simulated boxes.
#include "drivers/sim_camera/textured_object.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "drivers/sim_camera/procedural_texture.hpp"

namespace handover::drivers {

Eigen::Vector3d TexturedFace::normal() const {
  const Eigen::Vector3d n = (corners[1] - corners[0]).cross(corners[3] - corners[0]).normalized();
  const Eigen::Vector3d centre = (corners[0] + corners[1] + corners[2] + corners[3]) / 4.0;
  return n.dot(centre) >= 0.0 ? n : Eigen::Vector3d(-n);  // outwards of a box centred on 0
}

namespace {

constexpr double kTexelsPerMetre = 2560.0;  // 256 px per 10 cm

TextureStyle styleFor(double widthM, double heightM) {
  TextureStyle s;
  s.width = std::max(64u, static_cast<unsigned int>(std::lround(widthM * kTexelsPerMetre)));
  s.height = std::max(64u, static_cast<unsigned int>(std::lround(heightM * kTexelsPerMetre)));
  const double area = (s.width * s.height) / (256.0 * 256.0);
  s.blobs = static_cast<int>(70 * area);
  s.lines = static_cast<int>(40 * area);
  s.boxes = static_cast<int>(25 * area);
  s.glyphRows = std::max(2, static_cast<int>(7 * area));
  return s;
}

// The six faces of a box with half extents (a, b, c); each as (centre axis, u axis, v axis).
std::vector<TexturedFace> boxFaces(const Eigen::Vector3d& size) {
  const double a = size.x() / 2, b = size.y() / 2, c = size.z() / 2;
  using V = Eigen::Vector3d;
  std::vector<TexturedFace> f(6);
  // +z (front, seen from the grasp camera): u = +x, v = −y
  f[0] = {"front+z", {V(-a, b, c), V(a, b, c), V(a, -b, c), V(-a, -b, c)}, {}};
  f[1] = {"back-z", {V(a, b, -c), V(-a, b, -c), V(-a, -b, -c), V(a, -b, -c)}, {}};
  // +x (side): u = −z, v = −y
  f[2] = {"side+x", {V(a, b, c), V(a, b, -c), V(a, -b, -c), V(a, -b, c)}, {}};
  f[3] = {"side-x", {V(-a, b, -c), V(-a, b, c), V(-a, -b, c), V(-a, -b, -c)}, {}};
  f[4] = {"top+y", {V(-a, b, -c), V(a, b, -c), V(a, b, c), V(-a, b, c)}, {}};
  f[5] = {"bottom-y", {V(-a, -b, c), V(a, -b, c), V(a, -b, -c), V(-a, -b, -c)}, {}};
  return f;
}

void texture(TexturedFace& face, std::uint32_t seed) {
  const double w = (face.corners[1] - face.corners[0]).norm();
  const double h = (face.corners[3] - face.corners[0]).norm();
  face.texture = makeProceduralTexture(seed, styleFor(w, h));
}

}  // namespace

TexturedObject makeTexturedBox(const std::string& id, const Eigen::Vector3d& size,
                               std::uint32_t seed) {
  TexturedObject obj{id, size, boxFaces(size)};
  for (std::size_t k = 0; k < obj.faces.size(); ++k) {
    texture(obj.faces[k], seed * 7919u + static_cast<std::uint32_t>(k));
  }
  return obj;
}

TexturedObject makeTwinFaceBox(const std::string& id, const Eigen::Vector3d& size,
                               std::uint32_t seed) {
  TexturedObject obj = makeTexturedBox(id, size, seed);
  const TexturedFace& front = obj.faces[0];
  TexturedFace& side = obj.faces[2];
  const unsigned int w = side.texture.getWidth();
  const unsigned int h = side.texture.getHeight();
  // The side shows the front's right-hand strip again (same print), slightly different.
  const unsigned int left = front.texture.getWidth() > w ? front.texture.getWidth() - w : 0;
  side.texture = perturbTexture(cropTexture(front.texture, 0, left, h, w), seed + 101u);
  return obj;
}

}  // namespace handover::drivers
