// An RGB-D camera on V4L2 through OpenCV's VideoCapture: the colour stream of any UVC camera and,
// for a RealSense D4xx (whose colour and Z16 depth appear as UVC video nodes), the depth node read
// raw (FOURCC Z16, no RGB conversion), registered to colour with the calibration file. Each grab
// reads one colour and one depth frame, stamped on the monotonic clock. A read that fails is
// counted (Stale); after `failuresToDisconnect` in a row the port reports Disconnected, releases
// the device and tries to reopen it at most once per `reopenInterval`. Messages name the device.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "drivers/camera/depth_registration.hpp"
#include "drivers/camera/rgbd_calibration.hpp"
#include "drivers/ports/camera_port.hpp"

namespace cv {
class VideoCapture;
class Mat;
}  // namespace cv

namespace handover::drivers::camera {

struct UvcCameraOptions {
  std::string colorDevice = "/dev/video0";
  std::string depthDevice;  // "" → the colour camera has no depth (frames' depth stays 0)
  std::string calibration;  // rgbd_calibration.hpp file: sizes, intrinsics, registration
  double frameRate = 30.0;  // Hz asked of both streams
  int failuresToDisconnect = 10;
  double reopenInterval = 1.0;  // s
};

struct UvcCameraCounters {
  std::uint64_t frames = 0;
  std::uint64_t failedReads = 0;
  std::uint64_t reopenings = 0;
};

class UvcRgbdCamera final : public RgbdCameraPort {
 public:
  // Loads the calibration (std::runtime_error naming the file); opens nothing yet.
  explicit UvcRgbdCamera(UvcCameraOptions options);
  ~UvcRgbdCamera() override;

  // Opens both devices at the calibration's sizes; "" when they opened, else why, naming the
  // device ("camera /dev/video4: cannot open (…)").
  std::string open();
  bool grab(RgbdFrame& frame) override;

  const UvcCameraCounters& counters() const { return counters_; }
  const RgbdCalibration& calibration() const { return registration_.calibration(); }
  std::string lastError() const override { return lastError_; }

 private:
  std::string openDevice(cv::VideoCapture& capture, const std::string& device, bool depth);
  bool fail(RgbdFrame& frame, std::string message);

  UvcCameraOptions options_;
  DepthRegistration registration_;
  std::unique_ptr<cv::VideoCapture> color_, depth_;
  std::unique_ptr<cv::Mat> colorImage_, depthImage_;
  bool opened_ = false;
  int consecutiveFailures_ = 0;
  std::uint32_t sequence_ = 0;
  std::chrono::steady_clock::time_point nextReopen_{};
  UvcCameraCounters counters_;
  std::string lastError_;
};

}  // namespace handover::drivers::camera
