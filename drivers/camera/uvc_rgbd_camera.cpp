// The V4L2 RGB-D camera through OpenCV (uvc_rgbd_camera.hpp).
#include "drivers/camera/uvc_rgbd_camera.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "drivers/camera/image_conversion.hpp"

namespace handover::drivers::camera {

UvcRgbdCamera::UvcRgbdCamera(UvcCameraOptions options)
    : options_(std::move(options)),
      registration_(RgbdCalibration::load(options_.calibration)),
      color_(std::make_unique<cv::VideoCapture>()),
      depth_(std::make_unique<cv::VideoCapture>()),
      colorImage_(std::make_unique<cv::Mat>()),
      depthImage_(std::make_unique<cv::Mat>()) {}

UvcRgbdCamera::~UvcRgbdCamera() = default;

std::string UvcRgbdCamera::openDevice(cv::VideoCapture& capture, const std::string& device,
                                      bool depth) {
  const std::string name = "camera " + device;
  if (!std::filesystem::exists(device)) {
    return name + ": cannot open (" + std::strerror(ENOENT) + ")";
  }
  if (!capture.open(device, cv::CAP_V4L2)) return name + ": cannot open as a V4L2 video device";
  const PinholeIntrinsics& k =
      depth ? registration_.calibration().depth : registration_.calibration().color;
  if (depth) {
    capture.set(cv::CAP_PROP_FOURCC, cv::VideoWriter::fourcc('Z', '1', '6', ' '));
    capture.set(cv::CAP_PROP_CONVERT_RGB, 0);  // the raw 16-bit steps
  }
  capture.set(cv::CAP_PROP_FRAME_WIDTH, k.width);
  capture.set(cv::CAP_PROP_FRAME_HEIGHT, k.height);
  capture.set(cv::CAP_PROP_FPS, options_.frameRate);
  const int width = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH));
  const int height = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT));
  if (width != k.width || height != k.height) {
    capture.release();
    return name + ": gives " + std::to_string(width) + " × " + std::to_string(height) +
           " pixels, the calibration is for " + std::to_string(k.width) + " × " +
           std::to_string(k.height);
  }
  return {};
}

std::string UvcRgbdCamera::open() {
  opened_ = false;
  std::string problem = openDevice(*color_, options_.colorDevice, false);
  if (problem.empty() && !options_.depthDevice.empty()) {
    problem = openDevice(*depth_, options_.depthDevice, true);
  }
  if (!problem.empty()) {
    color_->release();
    depth_->release();
    lastError_ = problem;
    return problem;
  }
  opened_ = true;
  consecutiveFailures_ = 0;
  return {};
}

bool UvcRgbdCamera::fail(RgbdFrame& frame, std::string message) {
  ++counters_.failedReads;
  lastError_ = std::move(message);
  if (++consecutiveFailures_ >= options_.failuresToDisconnect && opened_) {
    opened_ = false;  // reopened below, at most once per reopenInterval
    color_->release();
    depth_->release();
    nextReopen_ = std::chrono::steady_clock::now();
  }
  frame.status = opened_ ? DeviceStatus::Stale : DeviceStatus::Disconnected;
  return false;
}

bool UvcRgbdCamera::grab(RgbdFrame& frame) {
  if (!opened_) {
    const auto now = std::chrono::steady_clock::now();
    if (now < nextReopen_) {
      frame.status = DeviceStatus::Disconnected;
      return false;
    }
    nextReopen_ = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(options_.reopenInterval));
    ++counters_.reopenings;
    if (const std::string problem = open(); !problem.empty()) {
      frame.status = DeviceStatus::Disconnected;
      return false;
    }
  }
  if (!color_->read(*colorImage_) || colorImage_->empty()) {
    return fail(frame, "camera " + options_.colorDevice + ": no colour frame");
  }
  const RgbdCalibration& calibration = registration_.calibration();
  if (!options_.depthDevice.empty()) {
    if (!depth_->read(*depthImage_) || depthImage_->empty()) {
      return fail(frame, "camera " + options_.depthDevice + ": no depth frame");
    }
    if (depthImage_->type() != CV_16UC1 || depthImage_->cols != calibration.depth.width ||
        depthImage_->rows != calibration.depth.height) {
      return fail(frame, "camera " + options_.depthDevice +
                             ": the depth frame is not 16-bit Z16 at the calibration's size");
    }
    if (!depthImage_->isContinuous()) *depthImage_ = depthImage_->clone();
    registration_.apply(depthImage_->ptr<std::uint16_t>(), frame.depth);
  } else {
    frame.depth.resize(static_cast<unsigned>(calibration.color.height),
                       static_cast<unsigned>(calibration.color.width), 0.0f);
  }
  if (colorImage_->type() != CV_8UC3 && colorImage_->type() != CV_8UC1) {
    return fail(frame, "camera " + options_.colorDevice + ": the colour frame is not 8-bit");
  }
  bgrToRgba(*colorImage_, frame.color);
  frame.intrinsics = intrinsicsOf(calibration.color);
  frame.stamp =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  frame.sequence = ++sequence_;
  frame.status = DeviceStatus::Ok;
  consecutiveFailures_ = 0;
  ++counters_.frames;
  return true;
}

}  // namespace handover::drivers::camera
