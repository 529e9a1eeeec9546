// Rendering of the simulated RGB-D frames (colour: vpImageSimulator; depth: ray casting).
#include "drivers/sim_camera/sim_rgbd_camera.hpp"

#include <visp3/core/vpColVector.h>
#include <visp3/robot/vpImageSimulator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace handover::drivers {

struct SimRgbdCamera::FacePlane {
  int index;
  Eigen::Vector3d origin;  // corner 0, camera frame
  Eigen::Vector3d u;       // corner 1 − corner 0
  Eigen::Vector3d v;       // corner 3 − corner 0
  Eigen::Vector3d normal;  // outwards
  double uu, vv;           // |u|², |v|²
};

namespace {

Eigen::Matrix4d toEigen(const vpHomogeneousMatrix& M) {
  Eigen::Matrix4d m;
  for (unsigned int i = 0; i < 4; ++i) {
    for (unsigned int j = 0; j < 4; ++j) m(i, j) = M[i][j];
  }
  return m;
}

}  // namespace

SimRgbdCamera::SimRgbdCamera(TexturedObject object, const SimCameraConfig& config)
    : object_(std::move(object)), config_(config), rng_(config.seed) {
  const double px = config_.width / (2.0 * std::tan(config_.horizontalFov / 2.0));
  intrinsics_.initPersProjWithoutDistortion(px, px, (config_.width - 1) / 2.0,
                                            (config_.height - 1) / 2.0);
  simulators_.resize(object_.faces.size());
  for (std::size_t k = 0; k < object_.faces.size(); ++k) {
    vpColVector X[4];
    for (int c = 0; c < 4; ++c) {
      X[c].resize(3);
      for (unsigned int a = 0; a < 3; ++a) X[c][a] = object_.faces[k].corners[c][a];
    }
    simulators_[k].setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
    simulators_[k].init(object_.faces[k].texture, X);
  }
  std::normal_distribution<float> n01(0.0f, 1.0f);
  noiseTable_.resize(1 << 16);
  for (float& v : noiseTable_) v = n01(rng_);
}

SimRgbdCamera::~SimRgbdCamera() = default;

void SimRgbdCamera::facePlanes(const vpHomogeneousMatrix& cMo, std::vector<FacePlane>& out) const {
  out.clear();
  const Eigen::Matrix4d T = toEigen(cMo);
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = T.topRightCorner<3, 1>();
  for (std::size_t k = 0; k < object_.faces.size(); ++k) {
    const TexturedFace& f = object_.faces[k];
    FacePlane p;
    p.index = static_cast<int>(k);
    p.origin = R * f.corners[0] + t;
    p.u = R * (f.corners[1] - f.corners[0]);
    p.v = R * (f.corners[3] - f.corners[0]);
    p.normal = R * f.normal();
    p.uu = p.u.squaredNorm();
    p.vv = p.v.squaredNorm();
    if (p.normal.dot(p.origin) < -1e-9) out.push_back(p);  // front-facing: camera on its outside
  }
}

int SimRgbdCamera::faceAt(const vpHomogeneousMatrix& cMo, double u, double v) const {
  std::vector<FacePlane> planes;
  facePlanes(cMo, planes);
  const Eigen::Vector3d d((u - intrinsics_.get_u0()) / intrinsics_.get_px(),
                          (v - intrinsics_.get_v0()) / intrinsics_.get_py(), 1.0);
  int best = -1;
  double bestZ = std::numeric_limits<double>::infinity();
  for (const FacePlane& p : planes) {
    const double den = p.normal.dot(d);
    if (std::abs(den) < 1e-12) continue;
    const double z = p.normal.dot(p.origin) / den;  // ray–plane: P = z·d
    if (!(z > 0.0) || z >= bestZ) continue;
    const Eigen::Vector3d q = z * d - p.origin;
    const double a = q.dot(p.u) / p.uu;
    const double b = q.dot(p.v) / p.vv;
    if (a < 0.0 || a > 1.0 || b < 0.0 || b > 1.0) continue;
    best = p.index;
    bestZ = z;
  }
  return best;
}

void SimRgbdCamera::render(const vpHomogeneousMatrix& cMo, RgbdFrame& frame, bool noise) {
  const unsigned int W = config_.width;
  const unsigned int H = config_.height;
  frame.color.resize(H, W, config_.background);
  frame.depth.resize(H, W, 0.0f);
  frame.intrinsics = intrinsics_;
  frame.status = DeviceStatus::Ok;

  std::vector<FacePlane> planes;
  facePlanes(cMo, planes);
  // Colour: the front faces of a convex box never overlap, so each is drawn on its own.
  for (const FacePlane& p : planes) {
    vpImageSimulator& sim = simulators_[static_cast<std::size_t>(p.index)];
    sim.setCleanPreviousImage(false);
    sim.setCameraPosition(cMo);
    sim.getImage(frame.color, intrinsics_);
  }
  // Depth: Z of the nearest front face hit by each pixel ray d = ((j − u0)/px, (i − v0)/py, 1).
  // In plain numbers rather than Eigen vectors: in the sanitized test build Eigen's expression
  // machinery took most of a frame's time (every camera-driven test pays it 30 times per
  // simulated second). Each dot product keeps the order of Eigen's 3-vector dot,
  // (x·x' + y·y') + z·z', so the depths are the same to the bit.
  struct Face {
    double nx, ny, nz;  // normal
    double ox, oy, oz;  // origin
    double ux, uy, uz, uu;
    double vx, vy, vz, vv;
    double nDotOrigin;
  };
  std::array<Face, 6> faces{};  // a box shows at most 3 front faces
  std::size_t faceCount = 0;
  for (const FacePlane& p : planes) {
    if (faceCount == faces.size()) break;
    faces[faceCount++] = {
        p.normal.x(), p.normal.y(), p.normal.z(), p.origin.x(), p.origin.y(),
        p.origin.z(), p.u.x(),      p.u.y(),      p.u.z(),      p.uu,
        p.v.x(),      p.v.y(),      p.v.z(),      p.vv,         p.normal.dot(p.origin)};
  }
  const double u0 = intrinsics_.get_u0(), v0 = intrinsics_.get_v0();
  const double ipx = 1.0 / intrinsics_.get_px(), ipy = 1.0 / intrinsics_.get_py();
  const auto maxRange = static_cast<double>(config_.maxRange);
  for (unsigned int i = 0; i < H; ++i) {
    const double dy = (i - v0) * ipy;
    float* depthRow = frame.depth[i];
    for (unsigned int j = 0; j < W; ++j) {
      const double dx = (j - u0) * ipx;
      double bestZ = std::numeric_limits<double>::infinity();
      for (std::size_t f = 0; f < faceCount; ++f) {
        const Face& p = faces[f];
        const double den = (p.nx * dx + p.ny * dy) + p.nz * 1.0;
        if (std::abs(den) < 1e-12) continue;
        const double z = p.nDotOrigin / den;
        if (!(z > 0.0) || z >= bestZ) continue;
        const double qx = z * dx - p.ox, qy = z * dy - p.oy, qz = z * 1.0 - p.oz;
        const double a = ((qx * p.ux + qy * p.uy) + qz * p.uz) / p.uu;
        const double b = ((qx * p.vx + qy * p.vy) + qz * p.vz) / p.vv;
        if (a < 0.0 || a > 1.0 || b < 0.0 || b > 1.0) continue;
        bestZ = z;
      }
      depthRow[j] = bestZ <= maxRange ? static_cast<float>(bestZ) : 0.0f;
    }
  }
  if (!noise) return;
  const std::size_t n = noiseTable_.size();
  std::size_t k = rng_() % n;
  const std::size_t stride = 1 + 2 * (rng_() % 1000);  // odd: visits the whole table
  auto next = [&] {
    k = (k + stride) % n;
    return noiseTable_[k];
  };
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double holes = config_.depthHoleFraction;
  const auto jitter = [&](unsigned char v) {
    const double x = v + config_.colorNoise * next();
    return static_cast<unsigned char>(std::clamp(std::lround(x), 0L, 255L));
  };
  for (unsigned int i = 0; i < H; ++i) {
    for (unsigned int j = 0; j < W; ++j) {
      vpRGBa& c = frame.color[i][j];
      c.R = jitter(c.R);
      c.G = jitter(c.G);
      c.B = jitter(c.B);
      float& z = frame.depth[i][j];
      if (z > 0.0f) {
        z += static_cast<float>(config_.depthNoise) * next();
        if (holes > 0.0 && unit(rng_) < holes) z = 0.0f;
      }
    }
  }
}

void SimRgbdCamera::setPoses(const vpHomogeneousMatrix& wMc, const vpHomogeneousMatrix& wMo,
                             double stamp) {
  wMc_ = wMc;
  wMo_ = wMo;
  stamp_ = stamp;
}

bool SimRgbdCamera::grab(RgbdFrame& frame) {
  render(wMc_.inverse() * wMo_, frame);
  frame.stamp = stamp_;
  frame.sequence = ++sequence_;
  return true;
}

}  // namespace handover::drivers
