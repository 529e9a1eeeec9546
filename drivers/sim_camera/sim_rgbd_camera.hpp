// Simulated eye-in-hand RGB-D camera: colour and depth of the box's textured planar faces by
// ray–plane intersection (ViSP's vpImageSimulator as the colour's reference), Gaussian noise and
// depth holes.
#pragma once

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <cstdint>
#include <list>
#include <random>
#include <vector>

#include "drivers/ports/camera_port.hpp"
#include "drivers/sim_camera/textured_object.hpp"

class vpImageSimulator;

namespace handover::drivers {

struct SimCameraConfig {
  unsigned int width = 320;
  unsigned int height = 240;
  double horizontalFov = 1.0;      // rad (px = width / (2·tan(fov/2)))
  double depthNoise = 0.0005;      // σ of the depth, m
  double colorNoise = 2.0;         // σ per channel, grey levels
  double depthHoleFraction = 0.0;  // fraction of pixels without depth (0)
  float maxRange = 2.0f;           // m; farther → no depth
  vpRGBa background = vpRGBa(90, 90, 95, 255);
  std::uint32_t seed = 1;
};

class SimRgbdCamera final : public RgbdCameraPort {
 public:
  SimRgbdCamera(TexturedObject object, const SimCameraConfig& config = {});
  ~SimRgbdCamera() override;
  SimRgbdCamera(const SimRgbdCamera&) = delete;
  SimRgbdCamera& operator=(const SimRgbdCamera&) = delete;

  const vpCameraParameters& intrinsics() const { return intrinsics_; }
  const TexturedObject& object() const { return object_; }
  const SimCameraConfig& config() const { return config_; }

  // Renders the object seen with pose cMo (object in camera frame) into `frame`.
  void render(const vpHomogeneousMatrix& cMo, RgbdFrame& frame, bool noise = true);
  // The colour vpImageSimulator draws for pose cMo (bilinear, no noise): the reference the
  // renderer is tested against.
  void renderReference(const vpHomogeneousMatrix& cMo, vpImage<vpRGBa>& colour) const;
  // Index of the face seen at pixel (u, v) for pose cMo, −1 for background (ground truth).
  int faceAt(const vpHomogeneousMatrix& cMo, double u, double v) const;
  // faceAt for every pixel, row by row (index i·width + j).
  std::vector<int> faceMap(const vpHomogeneousMatrix& cMo) const;

  // Port use: the poses the next grab() renders (set by the simulated world or a test).
  void setPoses(const vpHomogeneousMatrix& wMc, const vpHomogeneousMatrix& wMo, double stamp);
  bool grab(RgbdFrame& frame) override;

 private:
  struct FacePlane;
  void facePlanes(const vpHomogeneousMatrix& cMo, std::vector<FacePlane>& out) const;
  int faceOnRay(const std::vector<FacePlane>& planes, double u, double v) const;

  TexturedObject object_;
  SimCameraConfig config_;
  vpCameraParameters intrinsics_;
  mutable std::vector<vpImageSimulator> simulators_;  // renderReference only
  // Noise tables from N(0, 1) samples n_k (drawn once per process; each image row takes a run
  // of them from a random start, so that a row's noise is whole vectors of bytes and floats):
  // the colour offset ⌊σ_c·n_k + ½⌋ split into its positive and negative parts (0 on the alpha
  // bytes), the depth offset σ_z·n_k. Each is one image row longer than its starts' range.
  std::vector<std::uint8_t> colourRaise_;
  std::vector<std::uint8_t> colourLower_;
  std::vector<float> depthOffsets_;
  std::vector<vpRGBa> backgroundRow_;  // one image row of the background colour
  std::mt19937 rng_;
  vpHomogeneousMatrix wMc_;
  vpHomogeneousMatrix wMo_;
  double stamp_ = 0.0;
  std::uint32_t sequence_ = 0;
};

}  // namespace handover::drivers
