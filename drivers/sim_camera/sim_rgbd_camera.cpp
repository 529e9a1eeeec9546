// Rendering of the simulated RGB-D frames: colour and depth by ray casting the box's faces (one
// ray per pixel, bilinear texels), vpImageSimulator kept as the reference for the colour.
#include "drivers/sim_camera/sim_rgbd_camera.hpp"

#include <visp3/core/vpColVector.h>
#include <visp3/robot/vpImageSimulator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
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

// The texture at face coordinates (a, b) ∈ [0, 1]²: texel (a·(w − 1), b·(h − 1)), bilinear
// between its four neighbours (the last row and column clamp).
void bilinearTexel(const vpImage<vpRGBa>& texture, double a, double b, vpRGBa& out) {
  const unsigned int w = texture.getWidth();
  const unsigned int h = texture.getHeight();
  const double x = a * (w - 1);
  const double y = b * (h - 1);
  const auto j0 = std::min(static_cast<unsigned int>(x), w - 1);
  const auto i0 = std::min(static_cast<unsigned int>(y), h - 1);
  const unsigned int j1 = std::min(j0 + 1, w - 1);
  const unsigned int i1 = std::min(i0 + 1, h - 1);
  const double fx = x - j0;
  const double fy = y - i0;
  const vpRGBa& c00 = texture[i0][j0];
  const vpRGBa& c01 = texture[i0][j1];
  const vpRGBa& c10 = texture[i1][j0];
  const vpRGBa& c11 = texture[i1][j1];
  const auto mix = [&](unsigned char v00, unsigned char v01, unsigned char v10, unsigned char v11) {
    const double top = v00 + fx * (v01 - v00);
    const double bottom = v10 + fx * (v11 - v10);
    return static_cast<unsigned char>(top + fy * (bottom - top) + 0.5);
  };
  // Channel by channel: vpRGBa's assignment is not inline (a call per pixel).
  out.R = mix(c00.R, c01.R, c10.R, c11.R);
  out.G = mix(c00.G, c01.G, c10.G, c11.G);
  out.B = mix(c00.B, c01.B, c10.B, c11.B);
  out.A = 255;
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
  noiseTable_.resize(1 << 16);  // a power of two: render() cycles it with a mask
  for (float& v : noiseTable_) v = n01(rng_);
  colourOffsets_.resize(noiseTable_.size());
  depthOffsets_.resize(noiseTable_.size());
  for (std::size_t k = 0; k < noiseTable_.size(); ++k) {
    colourOffsets_[k] = static_cast<int>(std::floor(config_.colorNoise * noiseTable_[k] + 0.5));
    depthOffsets_[k] = static_cast<float>(config_.depthNoise) * noiseTable_[k];
  }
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
  // The background without vpRGBa's out-of-line assignment per pixel: one row, copied.
  frame.color.resize(H, W);
  if (H > 0 && W > 0) {
    vpRGBa* first = frame.color[0];
    for (unsigned int j = 0; j < W; ++j) {
      first[j].R = config_.background.R;
      first[j].G = config_.background.G;
      first[j].B = config_.background.B;
      first[j].A = config_.background.A;
    }
    // vpRGBa is four bytes (R, G, B, A) with a user-written assignment: copied as bytes.
    static_assert(sizeof(vpRGBa) == 4);
    for (unsigned int i = 1; i < H; ++i) {
      std::memcpy(static_cast<void*>(frame.color[i]), first, W * sizeof(vpRGBa));
    }
  }
  frame.depth.resize(H, W, 0.0f);
  frame.intrinsics = intrinsics_;
  frame.status = DeviceStatus::Ok;

  std::vector<FacePlane> planes;
  facePlanes(cMo, planes);
  // Colour and depth from one ray per pixel, d = ((j − u0)/px, (i − v0)/py, 1): the nearest
  // front face it hits gives Z and, at the hit's face coordinates (a, b) ∈ [0, 1]², the texel
  // (a·(w − 1), b·(h − 1)) of the face's texture, bilinearly interpolated — what
  // vpImageSimulator draws (renderReference: the same colours inside the faces, tested) in
  // a quarter of its time, and without its OpenMP threads (bench_vision BM_CameraRender).
  // In plain numbers rather than Eigen vectors (in the sanitized test build Eigen's expression
  // machinery took most of a frame's time), with what is constant along a row hoisted out of
  // the pixel loop: for d = (dx, dy, 1), n·d = nx·dx + (ny·dy + nz), z = n·o / n·d, and the hit's
  // face coordinates a = (z·(d·u) − o·u)/|u|², b = (z·(d·v) − o·v)/|v|².
  struct Face {
    double nx, ny, nz;  // normal
    double ox, oy, oz;  // origin
    double ux, uy, uz, uu;
    double vx, vy, vz, vv;
    double nDotOrigin;
    const vpImage<vpRGBa>* texture;
    double oDotU = 0.0, oDotV = 0.0, inverseUu = 0.0, inverseVv = 0.0;
    double rowDen = 0.0, rowDu = 0.0, rowDv = 0.0;  // the row's ny·dy + nz, uy·dy + uz, vy·dy + vz
  };
  std::array<Face, 6> faces{};  // a box shows at most 3 front faces
  std::size_t faceCount = 0;
  for (const FacePlane& p : planes) {
    if (faceCount == faces.size()) break;
    faces[faceCount++] = {p.normal.x(),
                          p.normal.y(),
                          p.normal.z(),
                          p.origin.x(),
                          p.origin.y(),
                          p.origin.z(),
                          p.u.x(),
                          p.u.y(),
                          p.u.z(),
                          p.uu,
                          p.v.x(),
                          p.v.y(),
                          p.v.z(),
                          p.vv,
                          p.normal.dot(p.origin),
                          &object_.faces[static_cast<std::size_t>(p.index)].texture};
    Face& face = faces[faceCount - 1];
    face.oDotU = (face.ox * face.ux + face.oy * face.uy) + face.oz * face.uz;
    face.oDotV = (face.ox * face.vx + face.oy * face.vy) + face.oz * face.vz;
    face.inverseUu = 1.0 / face.uu;
    face.inverseVv = 1.0 / face.vv;
  }
  const double u0 = intrinsics_.get_u0(), v0 = intrinsics_.get_v0();
  const double ipx = 1.0 / intrinsics_.get_px(), ipy = 1.0 / intrinsics_.get_py();
  const auto maxRange = static_cast<double>(config_.maxRange);
  // Only the pixels inside the faces' projection (a pixel ray outside it hits no face): the
  // projected corners' bounding box and a pixel of margin; the whole image when a corner is not
  // in front of the camera. The depths are the same, without the rays that cannot hit.
  unsigned int rowBegin = 0, rowEnd = H, columnBegin = 0, columnEnd = W;
  if (faceCount == 0) {
    rowEnd = 0;
  } else {
    double uMin = std::numeric_limits<double>::infinity(), uMax = -uMin;
    double vMin = uMin, vMax = -uMin;
    bool allInFront = true;
    for (std::size_t f = 0; f < faceCount && allInFront; ++f) {
      const Face& p = faces[f];
      for (int corner = 0; corner < 4; ++corner) {
        const double x = p.ox + ((corner & 1) != 0 ? p.ux : 0.0) + ((corner & 2) != 0 ? p.vx : 0.0);
        const double y = p.oy + ((corner & 1) != 0 ? p.uy : 0.0) + ((corner & 2) != 0 ? p.vy : 0.0);
        const double z = p.oz + ((corner & 1) != 0 ? p.uz : 0.0) + ((corner & 2) != 0 ? p.vz : 0.0);
        if (!(z > 1e-6)) {
          allInFront = false;
          break;
        }
        const double u = u0 + intrinsics_.get_px() * x / z;
        const double v = v0 + intrinsics_.get_py() * y / z;
        uMin = std::min(uMin, u);
        uMax = std::max(uMax, u);
        vMin = std::min(vMin, v);
        vMax = std::max(vMax, v);
      }
    }
    if (allInFront) {
      const auto clampTo = [](double value, unsigned int limit) {
        return static_cast<unsigned int>(std::clamp(value, 0.0, static_cast<double>(limit)));
      };
      columnBegin = clampTo(std::floor(uMin) - 1.0, W);
      columnEnd = clampTo(std::ceil(uMax) + 2.0, W);
      rowBegin = clampTo(std::floor(vMin) - 1.0, H);
      rowEnd = clampTo(std::ceil(vMax) + 2.0, H);
    }
  }
  for (unsigned int i = rowBegin; i < rowEnd; ++i) {
    const double dy = (i - v0) * ipy;
    for (std::size_t f = 0; f < faceCount; ++f) {
      Face& p = faces[f];
      p.rowDen = p.ny * dy + p.nz;
      p.rowDu = p.uy * dy + p.uz;
      p.rowDv = p.vy * dy + p.vz;
    }
    float* depthRow = frame.depth[i];
    vpRGBa* colourRow = frame.color[i];
    for (unsigned int j = columnBegin; j < columnEnd; ++j) {
      const double dx = (j - u0) * ipx;
      double bestZ = std::numeric_limits<double>::infinity();
      double bestA = 0.0, bestB = 0.0;
      const Face* best = nullptr;
      for (std::size_t f = 0; f < faceCount; ++f) {
        const Face& p = faces[f];
        const double den = p.nx * dx + p.rowDen;
        if (std::abs(den) < 1e-12) continue;
        const double z = p.nDotOrigin / den;
        if (!(z > 0.0) || z >= bestZ) continue;
        const double a = (z * (p.ux * dx + p.rowDu) - p.oDotU) * p.inverseUu;
        if (a < 0.0 || a > 1.0) continue;
        const double b = (z * (p.vx * dx + p.rowDv) - p.oDotV) * p.inverseVv;
        if (b < 0.0 || b > 1.0) continue;
        bestZ = z;
        bestA = a;
        bestB = b;
        best = &p;
      }
      if (best == nullptr) continue;  // the background (and no depth) the frame was filled with
      depthRow[j] = bestZ <= maxRange ? static_cast<float>(bestZ) : 0.0f;
      bilinearTexel(*best->texture, bestA, bestB, colourRow[j]);
    }
  }
  if (!noise) return;
  const std::size_t n = noiseTable_.size();  // a power of two (the constructor's)
  const std::size_t mask = n - 1;
  std::size_t k = rng_() % n;
  const std::size_t stride = 1 + 2 * (rng_() % 1000);  // odd: visits the whole table
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double holes = config_.depthHoleFraction;
  // Per sample k: the colour offset ⌊σ_c·n_k + ½⌋ and the depth offset σ_z·n_k (the tables of
  // the constructor). clamp(v + ⌊σ_c·n_k + ½⌋, 0, 255) is clamp(lround(v + σ_c·n_k), 0, 255)
  // whenever σ_c·n_k is exact in double (σ_c a power of two, as the default 2): the same frames
  // as rounding each sum, at a third of the cost.
  const auto jitter = [&](unsigned char v) {
    k = (k + stride) & mask;  // = (k + stride) % n
    return static_cast<unsigned char>(std::clamp(v + colourOffsets_[k], 0, 255));
  };
  for (unsigned int i = 0; i < H; ++i) {
    vpRGBa* colourRow = frame.color[i];
    float* depthRow = frame.depth[i];
    for (unsigned int j = 0; j < W; ++j) {
      vpRGBa& c = colourRow[j];
      c.R = jitter(c.R);
      c.G = jitter(c.G);
      c.B = jitter(c.B);
      float& z = depthRow[j];
      if (z > 0.0f) {
        k = (k + stride) & mask;
        z += depthOffsets_[k];
        if (holes > 0.0 && unit(rng_) < holes) z = 0.0f;
      }
    }
  }
}

void SimRgbdCamera::renderReference(const vpHomogeneousMatrix& cMo, vpImage<vpRGBa>& colour) const {
  colour.resize(config_.height, config_.width, config_.background);
  std::vector<FacePlane> planes;
  facePlanes(cMo, planes);
  // The front faces of a convex box never overlap, so each is drawn on its own.
  for (const FacePlane& p : planes) {
    vpImageSimulator& sim = simulators_[static_cast<std::size_t>(p.index)];
    sim.setCleanPreviousImage(false);
    sim.setCameraPosition(cMo);
    sim.getImage(colour, intrinsics_);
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
