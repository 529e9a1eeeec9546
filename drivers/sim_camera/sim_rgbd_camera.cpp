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

#ifdef __SSE2__
#include <emmintrin.h>
#endif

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

// Sizes of the noise tables (see the header): 1 MiB of colour offsets (a 640-pixel row takes
// 2.5 KiB of it, from one of 2^18 starts; a 640 × 480 frame draws 1.2 MiB, so its rows seldom
// share noise) and 2^18 depth offsets.
constexpr std::size_t kColourNoiseBytes = std::size_t{1} << 20;
constexpr std::size_t kDepthNoiseSamples = std::size_t{1} << 18;

// N(0, 1) samples shared by every camera of the process (drawn once, with a fixed seed: a
// camera's own seed picks the rows' starts); a study builds a camera per run.
const std::vector<float>& standardNormalSamples() {
  static const std::vector<float> samples = [] {
    std::mt19937 rng(0x5eed);
    std::normal_distribution<float> n01(0.0f, 1.0f);
    std::vector<float> out(std::size_t{1} << 21);
    for (float& v : out) v = n01(rng);
    return out;
  }();
  return samples;
}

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
#ifdef __SSE2__
  // The four channels at once in single precision (a grey level differs from the double
  // computation only where the value lies within ≈ 1e-5 of a half).
  const __m128i zero = _mm_setzero_si128();
  const auto channels = [&](const vpRGBa& c) {
    std::int32_t bits;
    std::memcpy(&bits, &c, sizeof bits);
    const __m128i bytes = _mm_unpacklo_epi8(_mm_cvtsi32_si128(bits), zero);
    return _mm_cvtepi32_ps(_mm_unpacklo_epi16(bytes, zero));
  };
  const __m128 wx = _mm_set1_ps(static_cast<float>(fx));
  const __m128 wy = _mm_set1_ps(static_cast<float>(fy));
  const __m128 v00 = channels(c00), v01 = channels(c01), v10 = channels(c10), v11 = channels(c11);
  const __m128 top = _mm_add_ps(v00, _mm_mul_ps(wx, _mm_sub_ps(v01, v00)));
  const __m128 bottom = _mm_add_ps(v10, _mm_mul_ps(wx, _mm_sub_ps(v11, v10)));
  const __m128 mixed =
      _mm_add_ps(_mm_add_ps(top, _mm_mul_ps(wy, _mm_sub_ps(bottom, top))), _mm_set1_ps(0.5f));
  const __m128i levels = _mm_cvttps_epi32(mixed);
  const __m128i packed = _mm_packus_epi16(_mm_packs_epi32(levels, zero), zero);
  const std::int32_t bits = _mm_cvtsi128_si32(packed) | static_cast<std::int32_t>(0xFF000000u);
  std::memcpy(static_cast<void*>(&out), &bits, sizeof bits);  // R, G, B, A = 255
#else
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
#endif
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
  // The colour and depth offsets from disjoint parts of the shared samples.
  const std::vector<float>& n01 = standardNormalSamples();
  const std::size_t rowBytes = std::size_t{4} * config_.width;
  colourRaise_.resize(kColourNoiseBytes + rowBytes);
  colourLower_.resize(colourRaise_.size());
  std::size_t next = 0;
  for (std::size_t k = 0; k < colourRaise_.size(); ++k) {
    if (k % 4 == 3) continue;  // the alpha byte of a pixel (rows start on a pixel): no noise
    const double offset =
        std::clamp(std::floor(config_.colorNoise * n01[next++ % n01.size()] + 0.5), -255.0, 255.0);
    colourRaise_[k] = static_cast<std::uint8_t>(std::max(offset, 0.0));
    colourLower_[k] = static_cast<std::uint8_t>(std::max(-offset, 0.0));
  }
  depthOffsets_.resize(kDepthNoiseSamples + config_.width);
  backgroundRow_.assign(config_.width, config_.background);
  for (float& offset : depthOffsets_) {
    offset = static_cast<float>(config_.depthNoise) * n01[next++ % n01.size()];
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

int SimRgbdCamera::faceOnRay(const std::vector<FacePlane>& planes, double u, double v) const {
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

int SimRgbdCamera::faceAt(const vpHomogeneousMatrix& cMo, double u, double v) const {
  std::vector<FacePlane> planes;
  facePlanes(cMo, planes);
  return faceOnRay(planes, u, v);
}

std::vector<int> SimRgbdCamera::faceMap(const vpHomogeneousMatrix& cMo) const {
  std::vector<FacePlane> planes;
  facePlanes(cMo, planes);
  std::vector<int> faces(std::size_t{config_.width} * config_.height);
  for (unsigned int i = 0; i < config_.height; ++i) {
    for (unsigned int j = 0; j < config_.width; ++j) {
      faces[std::size_t{i} * config_.width + j] = faceOnRay(planes, j, i);
    }
  }
  return faces;
}

void SimRgbdCamera::render(const vpHomogeneousMatrix& cMo, RgbdFrame& frame, bool noise) {
  const unsigned int W = config_.width;
  const unsigned int H = config_.height;
  // Each row is filled, cast and given its noise in one pass (below), while it is in the cache.
  frame.color.resize(H, W);
  frame.depth.resize(H, W);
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
  // Per row, the columns each face can cover: along the row, with den = nx·dx + rowDen (< 0 in
  // front of the camera: n·o < 0 for a front face), a·|u|²·den = P(dx) and b·|v|²·den = Q(dx)
  // are linear in dx, so 0 ≤ a ≤ 1 and 0 ≤ b ≤ 1 are the five half-lines den ≤ 0, P ≤ 0,
  // |u|²·den − P ≤ 0, Q ≤ 0, |v|²·den − Q ≤ 0, each c1·dx + c0 ≤ 0. Their interval, two pixels
  // wider on each side, holds every pixel the ray test below can draw for that face (it decides
  // each pixel as before): the pixels of a row outside every face's interval are not cast.
  struct HalfLine {
    double c1, c0;
  };
  const double px = intrinsics_.get_px();
  std::array<int, 6> spanBegin{}, spanEnd{};  // [begin, end) columns of each face in this row
  const auto castRow = [&](unsigned int i) {
    const double dy = (i - v0) * ipy;
    int rowSpanBegin = static_cast<int>(columnEnd), rowSpanEnd = static_cast<int>(columnBegin);
    for (std::size_t f = 0; f < faceCount; ++f) {
      Face& p = faces[f];
      p.rowDen = p.ny * dy + p.nz;
      p.rowDu = p.uy * dy + p.uz;
      p.rowDv = p.vy * dy + p.vz;
      const double p1 = p.nDotOrigin * p.ux - p.oDotU * p.nx;
      const double p0 = p.nDotOrigin * p.rowDu - p.oDotU * p.rowDen;
      const double q1 = p.nDotOrigin * p.vx - p.oDotV * p.nx;
      const double q0 = p.nDotOrigin * p.rowDv - p.oDotV * p.rowDen;
      const std::array<HalfLine, 5> halfLines{{{p.nx, p.rowDen},
                                               {p1, p0},
                                               {p.uu * p.nx - p1, p.uu * p.rowDen - p0},
                                               {q1, q0},
                                               {p.vv * p.nx - q1, p.vv * p.rowDen - q0}}};
      double lo = -std::numeric_limits<double>::infinity();
      double hi = std::numeric_limits<double>::infinity();
      bool empty = false;
      for (const HalfLine& h : halfLines) {
        if (h.c1 > 0.0) {
          hi = std::min(hi, -h.c0 / h.c1);
        } else if (h.c1 < 0.0) {
          lo = std::max(lo, -h.c0 / h.c1);
        } else if (h.c0 > 0.0) {
          empty = true;
        }
      }
      const double first =
          std::max(std::floor(u0 + lo * px) - 2.0, static_cast<double>(columnBegin));
      const double last = std::min(std::ceil(u0 + hi * px) + 3.0, static_cast<double>(columnEnd));
      if (empty || !(first < last)) {
        spanBegin[f] = spanEnd[f] = 0;
        continue;
      }
      spanBegin[f] = static_cast<int>(first);
      spanEnd[f] = static_cast<int>(last);
      rowSpanBegin = std::min(rowSpanBegin, spanBegin[f]);
      rowSpanEnd = std::max(rowSpanEnd, spanEnd[f]);
    }
    float* depthRow = frame.depth[i];
    vpRGBa* colourRow = frame.color[i];
    for (int j = rowSpanBegin; j < rowSpanEnd; ++j) {
      const double dx = (j - u0) * ipx;
      double bestZ = std::numeric_limits<double>::infinity();
      double bestA = 0.0, bestB = 0.0;
      const Face* best = nullptr;
      for (std::size_t f = 0; f < faceCount; ++f) {
        if (j < spanBegin[f] || j >= spanEnd[f]) continue;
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
      if (best == nullptr) continue;  // the background (and no depth) the row was filled with
      depthRow[j] = bestZ <= maxRange ? static_cast<float>(bestZ) : 0.0f;
      bilinearTexel(*best->texture, bestA, bestB, colourRow[j]);
    }
  };
  // Each row's noise: a run of the tables from a random start (a pixel's first byte for the
  // colour). v + ⌊σ_c·n + ½⌋ clamped to [0, 255] is (v ⊕ raise) ⊖ lower with saturating byte
  // arithmetic (one of raise, lower is 0), sixteen bytes at a time; the depth gets σ_z·n where
  // it has a depth (z > 0), four floats at a time.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double holes = config_.depthHoleFraction;
  const std::size_t rowBytes = std::size_t{4} * W;
  const auto noiseRow = [&](unsigned int i) {
    auto* bytes = reinterpret_cast<std::uint8_t*>(frame.color[i]);
    const std::size_t colourStart = 4 * (rng_() % (kColourNoiseBytes / 4));
    const std::uint8_t* raise = colourRaise_.data() + colourStart;
    const std::uint8_t* lower = colourLower_.data() + colourStart;
    std::size_t k = 0;
#ifdef __SSE2__
    for (; k + 16 <= rowBytes; k += 16) {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bytes + k));
      const __m128i up = _mm_loadu_si128(reinterpret_cast<const __m128i*>(raise + k));
      const __m128i down = _mm_loadu_si128(reinterpret_cast<const __m128i*>(lower + k));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(bytes + k),
                       _mm_subs_epu8(_mm_adds_epu8(v, up), down));
    }
#endif
    for (; k < rowBytes; ++k) {
      const int v = bytes[k] + raise[k] - lower[k];
      bytes[k] = static_cast<std::uint8_t>(std::clamp(v, 0, 255));
    }
    float* depthRow = frame.depth[i];
    const float* offsets = depthOffsets_.data() + rng_() % kDepthNoiseSamples;
    unsigned int j = 0;
#ifdef __SSE2__
    const __m128 zero = _mm_setzero_ps();
    for (; j + 4 <= W; j += 4) {
      const __m128 z = _mm_loadu_ps(depthRow + j);
      const __m128 offset = _mm_and_ps(_mm_cmpgt_ps(z, zero), _mm_loadu_ps(offsets + j));
      _mm_storeu_ps(depthRow + j, _mm_add_ps(z, offset));
    }
#endif
    for (; j < W; ++j) {
      if (depthRow[j] > 0.0f) depthRow[j] += offsets[j];
    }
    if (holes > 0.0) {
      for (j = 0; j < W; ++j) {
        if (depthRow[j] > 0.0f && unit(rng_) < holes) depthRow[j] = 0.0f;
      }
    }
  };
  // vpRGBa is four bytes (R, G, B, A) with a user-written assignment: the background row is
  // copied as bytes.
  static_assert(sizeof(vpRGBa) == 4);
  for (unsigned int i = 0; i < H; ++i) {
    std::memcpy(static_cast<void*>(frame.color[i]), backgroundRow_.data(), W * sizeof(vpRGBa));
    std::fill_n(frame.depth[i], W, 0.0f);
    if (i >= rowBegin && i < rowEnd) castRow(i);
    if (noise) noiseRow(i);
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
