// Reading and writing an RGB-D calibration file (rgbd_calibration.hpp).
#include "drivers/camera/rgbd_calibration.hpp"

#include <Eigen/LU>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace handover::drivers::camera {
namespace {

constexpr const char* kHeader = "handover-studio rgbd-calibration 1";

struct Line {
  int number = 0;
  std::vector<std::string> words;
};

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  throw std::runtime_error(source + ":" + std::to_string(line) + ": " + what);
}

std::vector<double> numbers(const std::string& source, const Line& line, std::size_t count) {
  if (line.words.size() != count + 1) {
    fail(source, line.number,
         "'" + line.words[0] + "' takes " + std::to_string(count) + " numbers, found " +
             std::to_string(line.words.size() - 1));
  }
  std::vector<double> values;
  for (std::size_t i = 1; i < line.words.size(); ++i) {
    std::size_t used = 0;
    double value = NAN;
    try {
      value = std::stod(line.words[i], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != line.words[i].size() || !std::isfinite(value)) {
      fail(source, line.number,
           "'" + line.words[i] + "' in '" + line.words[0] + "' is not a finite number");
    }
    values.push_back(value);
  }
  return values;
}

PinholeIntrinsics intrinsicsOf(const std::string& source, const Line& line) {
  const std::vector<double> v = numbers(source, line, 6);
  PinholeIntrinsics k;
  k.width = static_cast<int>(v[0]);
  k.height = static_cast<int>(v[1]);
  k.fx = v[2];
  k.fy = v[3];
  k.cx = v[4];
  k.cy = v[5];
  if (v[0] != k.width || v[1] != k.height || k.width < 16 || k.height < 16 || k.width > 8192 ||
      k.height > 8192) {
    fail(source, line.number,
         "'" + line.words[0] + "': width and height are whole pixels in [16, 8192]");
  }
  if (!(k.fx > 0.0) || !(k.fy > 0.0)) {
    fail(source, line.number, "'" + line.words[0] + "': the focal lengths must be > 0 pixels");
  }
  return k;
}

}  // namespace

RgbdCalibration RgbdCalibration::load(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open the camera calibration");
  std::ostringstream text;
  text << file.rdbuf();
  return parse(text.str(), path);
}

RgbdCalibration RgbdCalibration::parse(const std::string& text, const std::string& source) {
  std::vector<Line> lines;
  std::istringstream stream(text);
  std::string raw;
  int number = 0;
  while (std::getline(stream, raw)) {
    ++number;
    if (const auto hash = raw.find('#'); hash != std::string::npos) raw.erase(hash);
    std::istringstream words(raw);
    Line line{number, {}};
    for (std::string word; words >> word;) line.words.push_back(word);
    if (!line.words.empty()) lines.push_back(std::move(line));
  }
  if (lines.empty())
    fail(source, 1, std::string("empty; the first line must be '") + kHeader + "'");
  std::string header;
  for (const std::string& w : lines[0].words) header += (header.empty() ? "" : " ") + w;
  if (header != kHeader) {
    fail(source, lines[0].number, "'" + header + "' is not '" + kHeader + "'");
  }
  RgbdCalibration c;
  bool haveColor = false, haveDepth = false, haveUnit = false, haveExtrinsics = false;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const Line& line = lines[i];
    const std::string& key = line.words[0];
    if (key == "color") {
      c.color = intrinsicsOf(source, line);
      haveColor = true;
    } else if (key == "depth") {
      if (line.words.size() == 2 && line.words[1] == "aligned") {
        c.depthAligned = true;
      } else {
        c.depth = intrinsicsOf(source, line);
      }
      haveDepth = true;
    } else if (key == "depth_unit") {
      c.depthUnit = numbers(source, line, 1)[0];
      if (!(c.depthUnit > 0.0) || c.depthUnit > 0.1) {
        fail(source, line.number, "depth_unit is metres per raw step in (0, 0.1]");
      }
      haveUnit = true;
    } else if (key == "depth_to_color") {
      const std::vector<double> v = numbers(source, line, 12);
      for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 3; ++k)
          c.depthToColorRotation(r, k) = v[static_cast<std::size_t>(3 * r + k)];
      }
      c.depthToColorTranslation = Eigen::Vector3d(v[9], v[10], v[11]);
      const Eigen::Matrix3d& R = c.depthToColorRotation;
      if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-4 ||
          std::abs(R.determinant() - 1.0) > 1e-4) {
        fail(source, line.number,
             "depth_to_color: the 3 × 3 part is not a rotation (RᵀR = I, det R = 1)");
      }
      if (c.depthToColorTranslation.norm() > 0.5) {
        fail(source, line.number, "depth_to_color: the translation is in metres, at most 0.5");
      }
      haveExtrinsics = true;
    } else {
      fail(source, line.number,
           "unknown item '" + key + "' (allowed: color, depth, depth_unit, depth_to_color)");
    }
  }
  const int last = lines.back().number;
  if (!haveColor) fail(source, last, "no 'color' line");
  if (!haveDepth) fail(source, last, "no 'depth' line ('depth aligned' when it is registered)");
  if (!haveUnit) fail(source, last, "no 'depth_unit' line");
  if (c.depthAligned) {
    if (haveExtrinsics) fail(source, last, "'depth aligned' takes no depth_to_color");
    c.depth = c.color;
  } else if (!haveExtrinsics) {
    fail(source, last, "no 'depth_to_color' line (needed unless 'depth aligned')");
  }
  return c;
}

std::string RgbdCalibration::format() const {
  std::ostringstream out;
  out << std::setprecision(17);
  const auto intrinsics = [&](const char* key, const PinholeIntrinsics& k) {
    out << key << ' ' << k.width << ' ' << k.height << ' ' << k.fx << ' ' << k.fy << ' ' << k.cx
        << ' ' << k.cy << '\n';
  };
  out << kHeader << '\n';
  intrinsics("color", color);
  if (depthAligned) {
    out << "depth aligned\n";
  } else {
    intrinsics("depth", depth);
  }
  out << "depth_unit " << depthUnit << '\n';
  if (!depthAligned) {
    out << "depth_to_color";
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) out << ' ' << depthToColorRotation(r, k);
    }
    for (int k = 0; k < 3; ++k) out << ' ' << depthToColorTranslation[k];
    out << '\n';
  }
  return out.str();
}

}  // namespace handover::drivers::camera
