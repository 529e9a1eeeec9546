// The recorded-frames camera and its writer (frame_folder.hpp).
#include "drivers/camera/frame_folder.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "drivers/camera/image_conversion.hpp"

namespace handover::drivers::camera {
namespace {

constexpr const char* kIndexHeader = "# handover-studio rgbd-frames 1";
constexpr const char* kColumns = "sequence,stamp,color,depth";

std::string joinPath(const std::string& folder, const std::string& name) {
  return (std::filesystem::path(folder) / name).string();
}

// "FILE: W × H pixels; camera.cal says W' × H'".
std::string sizeMismatch(const std::string& file, const cv::Mat& image,
                         const PinholeIntrinsics& expected) {
  return file + ": " + std::to_string(image.cols) + " × " + std::to_string(image.rows) +
         " pixels; camera.cal says " + std::to_string(expected.width) + " × " +
         std::to_string(expected.height);
}

}  // namespace

FolderCamera::FolderCamera(const std::string& folder, bool paced)
    : folder_(folder),
      paced_(paced),
      registration_(RgbdCalibration::load(joinPath(folder, "camera.cal"))) {
  const std::string indexPath = joinPath(folder, "frames.csv");
  std::ifstream index(indexPath);
  if (!index) throw std::runtime_error(indexPath + ": cannot open the frame index");
  std::string line;
  int number = 0;
  bool sawHeader = false, sawColumns = false;
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error(indexPath + ":" + std::to_string(number) + ": " + what);
  };
  while (std::getline(index, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (!sawHeader) {
      if (line != kIndexHeader) fail("'" + line + "' is not '" + kIndexHeader + "'");
      sawHeader = true;
      continue;
    }
    if (line[0] == '#') continue;
    if (!sawColumns) {
      if (line != kColumns) fail("the columns are '" + line + "', expected '" + kColumns + "'");
      sawColumns = true;
      continue;
    }
    std::vector<std::string> fields;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
    if (fields.size() != 4)
      fail("a frame has 4 fields (" + std::string(kColumns) + "), found " +
           std::to_string(fields.size()));
    Entry entry;
    try {
      std::size_t used = 0;
      const unsigned long sequence = std::stoul(fields[0], &used);
      if (used != fields[0].size() || sequence > 0xFFFFFFFFul) throw std::invalid_argument("");
      entry.sequence = static_cast<std::uint32_t>(sequence);
      entry.stamp = std::stod(fields[1], &used);
      if (used != fields[1].size() || !std::isfinite(entry.stamp)) throw std::invalid_argument("");
    } catch (const std::exception&) {
      fail("sequence '" + fields[0] + "' and stamp '" + fields[1] +
           "' must be a whole number and a finite time in seconds");
    }
    if (!entries_.empty()) {
      if (entry.sequence <= entries_.back().sequence) fail("the sequence numbers must increase");
      if (entry.stamp < entries_.back().stamp) fail("the stamps must not go back in time");
    }
    if (fields[2].empty() || fields[3].empty()) fail("a frame names its colour and its depth file");
    entry.color = joinPath(folder, fields[2]);
    entry.depth = joinPath(folder, fields[3]);
    entries_.push_back(std::move(entry));
  }
  if (!sawColumns) {
    throw std::runtime_error(indexPath + ": no frames (the header '" + std::string(kIndexHeader) +
                             "' and the line '" + kColumns + "' come first)");
  }
}

bool FolderCamera::fail(RgbdFrame& frame, DeviceStatus status, std::string message) {
  frame.status = status;
  lastError_ = std::move(message);
  return false;
}

bool FolderCamera::grab(RgbdFrame& frame) {
  if (next_ >= entries_.size()) {
    return fail(
        frame, DeviceStatus::Disconnected,
        folder_ + ": the end of the recorded frames (" + std::to_string(entries_.size()) + ")");
  }
  const Entry& entry = entries_[next_++];
  if (next_ > 1) {
    const std::uint32_t previous = entries_[next_ - 2].sequence;
    counters_.dropped += entry.sequence - previous - 1;
  }
  if (paced_) {
    if (!started_) {
      started_ = true;
      wallStart_ = std::chrono::steady_clock::now();
    }
    const double due = entry.stamp - entries_.front().stamp;
    std::this_thread::sleep_until(wallStart_ +
                                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(due)));
  }
  const RgbdCalibration& calibration = registration_.calibration();
  const cv::Mat color = cv::imread(entry.color, cv::IMREAD_COLOR);
  if (color.empty()) {
    ++counters_.corrupt;
    return fail(frame, DeviceStatus::Fault,
                entry.color + ": cannot read the colour image (missing, or not an image)");
  }
  if (color.cols != calibration.color.width || color.rows != calibration.color.height) {
    ++counters_.corrupt;
    return fail(frame, DeviceStatus::Fault, sizeMismatch(entry.color, color, calibration.color));
  }
  const cv::Mat depth = cv::imread(entry.depth, cv::IMREAD_ANYDEPTH);
  if (depth.empty() || depth.type() != CV_16UC1) {
    ++counters_.corrupt;
    return fail(frame, DeviceStatus::Fault,
                entry.depth + ": cannot read a 16-bit single-channel depth image" +
                    (depth.empty() ? std::string(" (missing, or not an image)") : std::string()));
  }
  if (depth.cols != calibration.depth.width || depth.rows != calibration.depth.height) {
    ++counters_.corrupt;
    return fail(frame, DeviceStatus::Fault, sizeMismatch(entry.depth, depth, calibration.depth));
  }
  bgrToRgba(color, frame.color);
  const cv::Mat continuous = depth.isContinuous() ? depth : depth.clone();
  registration_.apply(continuous.ptr<std::uint16_t>(), frame.depth);
  frame.intrinsics = intrinsicsOf(calibration.color);
  frame.stamp = entry.stamp;
  frame.sequence = entry.sequence;
  frame.status = DeviceStatus::Ok;
  ++counters_.frames;
  return true;
}

FrameFolderWriter::FrameFolderWriter(const std::string& folder, double depthUnit)
    : folder_(folder), depthUnit_(depthUnit) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  const std::string indexPath = joinPath(folder, "frames.csv");
  index_.open(indexPath, std::ios::trunc);
  if (error || !index_) {
    throw std::runtime_error(folder + ": cannot write the recorded frames here" +
                             (error ? " (" + error.message() + ")" : std::string()));
  }
  index_ << kIndexHeader << '\n' << kColumns << '\n';
}

void FrameFolderWriter::append(const RgbdFrame& frame) {
  const unsigned width = frame.color.getWidth(), height = frame.color.getHeight();
  if (written_ == 0) {
    RgbdCalibration calibration;
    calibration.color.width = static_cast<int>(width);
    calibration.color.height = static_cast<int>(height);
    calibration.color.fx = frame.intrinsics.get_px();
    calibration.color.fy = frame.intrinsics.get_py();
    calibration.color.cx = frame.intrinsics.get_u0();
    calibration.color.cy = frame.intrinsics.get_v0();
    calibration.depthAligned = true;
    calibration.depth = calibration.color;
    calibration.depthUnit = depthUnit_;
    const std::string path = joinPath(folder_, "camera.cal");
    std::ofstream out(path, std::ios::trunc);
    out << calibration.format();
    if (!out) throw std::runtime_error(path + ": cannot be written");
  }
  char colorName[32], depthName[32];
  std::snprintf(colorName, sizeof colorName, "color_%06u.png", frame.sequence);
  std::snprintf(depthName, sizeof depthName, "depth_%06u.png", frame.sequence);
  cv::Mat color;
  rgbaToBgr(frame.color, color);
  cv::Mat depth(static_cast<int>(height), static_cast<int>(width), CV_16UC1);
  for (unsigned v = 0; v < height; ++v) {
    auto* row = depth.ptr<std::uint16_t>(static_cast<int>(v));
    for (unsigned u = 0; u < width; ++u) {
      const bool sized = frame.depth.getWidth() == width && frame.depth.getHeight() == height;
      const double metres = sized ? frame.depth[v][u] : 0.0;
      const double steps =
          std::isfinite(metres) && metres > 0.0 ? std::round(metres / depthUnit_) : 0.0;
      row[u] = static_cast<std::uint16_t>(std::min(steps, 65535.0));
    }
  }
  for (const auto& [name, image] : {std::pair<const char*, const cv::Mat*>{colorName, &color},
                                    std::pair<const char*, const cv::Mat*>{depthName, &depth}}) {
    const std::string path = joinPath(folder_, name);
    if (!cv::imwrite(path, *image)) throw std::runtime_error(path + ": cannot be written");
  }
  char line[128];
  std::snprintf(line, sizeof line, "%u,%.6f,%s,%s\n", frame.sequence, frame.stamp, colorName,
                depthName);
  index_ << line << std::flush;
  if (!index_) throw std::runtime_error(joinPath(folder_, "frames.csv") + ": cannot be written");
  ++written_;
}

}  // namespace handover::drivers::camera
