// Reading and writing of the offline target images, with validation of sizes and intrinsics.
#include "core/vision/target_image.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace handover::core {

namespace {

constexpr std::array<char, 8> kMagic = {'H', 'V', 'T', 'A', 'R', 'G', 'E', 'T'};
constexpr std::uint32_t kVersion = 1;
constexpr double kDepthUnit = 1e-4;  // m per stored unit (0.1 mm)

struct Header {
  std::array<char, 8> magic;
  std::uint32_t version;
  std::uint32_t width;
  std::uint32_t height;
  std::uint32_t reserved;
  double px, py, u0, v0;
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("target image '" + path + "': " + what);
}

void checkIntrinsics(const std::string& path, double px, double py, double u0, double v0,
                     unsigned int w, unsigned int h) {
  std::ostringstream s;
  if (!std::isfinite(px) || !std::isfinite(py) || !(px >= 1.0) || !(py >= 1.0)) {
    s << "focal lengths px=" << px << ", py=" << py << " are invalid; allowed: finite and >= 1 "
      << "pixel";
    fail(path, s.str());
  }
  if (!std::isfinite(u0) || !std::isfinite(v0) || u0 < 0.0 || u0 > w || v0 < 0.0 || v0 > h) {
    s << "principal point (u0=" << u0 << ", v0=" << v0 << ") is outside the image; allowed: "
      << "0 ≤ u0 ≤ " << w << ", 0 ≤ v0 ≤ " << h;
    fail(path, s.str());
  }
}

bool close(double a, double b, double tol) {
  return std::abs(a - b) <= tol * std::abs(b);
}

}  // namespace

void saveTargetImage(const std::string& path, const TargetImage& target) {
  const unsigned int w = target.color.getWidth();
  const unsigned int h = target.color.getHeight();
  if (target.depth.getWidth() != w || target.depth.getHeight() != h) {
    fail(path, "colour and depth sizes differ; they must be equal");
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) fail(path, "cannot be opened for writing");
  Header header{kMagic,
                kVersion,
                w,
                h,
                0,
                target.intrinsics.get_px(),
                target.intrinsics.get_py(),
                target.intrinsics.get_u0(),
                target.intrinsics.get_v0()};
  out.write(reinterpret_cast<const char*>(&header), sizeof(header));
  std::vector<unsigned char> rgb(static_cast<std::size_t>(w) * 3);
  for (unsigned int i = 0; i < h; ++i) {
    for (unsigned int j = 0; j < w; ++j) {
      const vpRGBa& c = target.color[i][j];
      rgb[3 * j] = c.R;
      rgb[3 * j + 1] = c.G;
      rgb[3 * j + 2] = c.B;
    }
    out.write(reinterpret_cast<const char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
  }
  std::vector<std::uint16_t> row(w);
  for (unsigned int i = 0; i < h; ++i) {
    for (unsigned int j = 0; j < w; ++j) {
      const double d = target.depth[i][j];
      const double units = std::isfinite(d) && d > 0.0 ? std::round(d / kDepthUnit) : 0.0;
      row[j] = static_cast<std::uint16_t>(
          std::min<double>(units, std::numeric_limits<std::uint16_t>::max()));
    }
    out.write(reinterpret_cast<const char*>(row.data()),
              static_cast<std::streamsize>(row.size() * sizeof(std::uint16_t)));
  }
  if (!out) fail(path, "write failed");
}

TargetImage loadTargetImage(const std::string& path,
                            const std::optional<TargetExpectation>& expected) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) fail(path, "cannot be opened (missing or unreadable); expected a .hvt target file");
  const std::streamoff fileSize = in.tellg();
  in.seekg(0);
  Header header{};
  if (fileSize < static_cast<std::streamoff>(sizeof(Header)) ||
      !in.read(reinterpret_cast<char*>(&header), sizeof(header))) {
    fail(path, "is too short for a target header (" + std::to_string(sizeof(Header)) + " bytes)");
  }
  if (header.magic != kMagic) fail(path, "is not a target image (magic 'HVTARGET' missing)");
  if (header.version != kVersion) {
    fail(path, "has format version " + std::to_string(header.version) +
                   "; allowed: " + std::to_string(kVersion));
  }
  const unsigned int w = header.width;
  const unsigned int h = header.height;
  if (w < kTargetMinSide || h < kTargetMinSide || w > kTargetMaxSide || h > kTargetMaxSide) {
    fail(path, "has size " + std::to_string(w) + "x" + std::to_string(h) +
                   "; allowed: " + std::to_string(kTargetMinSide) + ".." +
                   std::to_string(kTargetMaxSide) + " pixels per side");
  }
  const std::streamoff expectedSize =
      static_cast<std::streamoff>(sizeof(Header)) + static_cast<std::streamoff>(w) * h * (3 + 2);
  if (fileSize != expectedSize) {
    fail(path, "is " + std::to_string(fileSize) + " bytes but a " + std::to_string(w) + "x" +
                   std::to_string(h) + " target must be " + std::to_string(expectedSize) +
                   " bytes (truncated or corrupt)");
  }
  checkIntrinsics(path, header.px, header.py, header.u0, header.v0, w, h);
  if (expected) {
    if ((expected->width != 0 && expected->width != w) ||
        (expected->height != 0 && expected->height != h)) {
      fail(path, "has size " + std::to_string(w) + "x" + std::to_string(h) +
                     " but the camera delivers " + std::to_string(expected->width) + "x" +
                     std::to_string(expected->height) + "; allowed: the camera's size");
    }
    if (expected->intrinsics) {
      const vpCameraParameters& c = *expected->intrinsics;
      const double tol = expected->intrinsicsTolerance;
      if (!close(header.px, c.get_px(), tol) || !close(header.py, c.get_py(), tol) ||
          !close(header.u0, c.get_u0(), tol) || !close(header.v0, c.get_v0(), tol)) {
        std::ostringstream s;
        s << "has intrinsics (px=" << header.px << ", py=" << header.py << ", u0=" << header.u0
          << ", v0=" << header.v0 << ") but the camera has (px=" << c.get_px()
          << ", py=" << c.get_py() << ", u0=" << c.get_u0() << ", v0=" << c.get_v0()
          << "); allowed: equal within a relative " << tol;
        fail(path, s.str());
      }
    }
  }
  TargetImage target;
  target.intrinsics.initPersProjWithoutDistortion(header.px, header.py, header.u0, header.v0);
  target.color.resize(h, w);
  target.depth.resize(h, w);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(w) * 3);
  for (unsigned int i = 0; i < h; ++i) {
    in.read(reinterpret_cast<char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
    for (unsigned int j = 0; j < w; ++j) {
      target.color[i][j] = vpRGBa(rgb[3 * j], rgb[3 * j + 1], rgb[3 * j + 2], 255);
    }
  }
  std::vector<std::uint16_t> row(w);
  for (unsigned int i = 0; i < h; ++i) {
    in.read(reinterpret_cast<char*>(row.data()),
            static_cast<std::streamsize>(row.size() * sizeof(std::uint16_t)));
    for (unsigned int j = 0; j < w; ++j) {
      target.depth[i][j] = static_cast<float>(row[j] * kDepthUnit);
    }
  }
  if (!in) fail(path, "read failed");
  return target;
}

}  // namespace handover::core
