// A folder of recorded RGB-D frames as a camera, and its writer. The folder holds `camera.cal`
// (rgbd_calibration.hpp) and `frames.csv`:
//
//   # handover-studio rgbd-frames 1
//   sequence,stamp,color,depth
//   0,0.000000,color_000000.png,depth_000000.png
//
// colour as 8-bit images (PNG, or any format OpenCV reads), depth as 16-bit single-channel PNG
// in the calibration's depth_unit, registered to colour by the port when the calibration says it
// is not. FolderCamera plays the frames back — paced at their recorded stamps, or as fast as
// grab() is called; the drops of the recording (gaps in the sequence) are counted (counters()), a
// frame that does not read and the end of the folder are the port's status with a message naming
// the file.
// FrameFolderWriter writes what a camera port delivered (depth already registered).
#pragma once

#include <chrono>
#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "drivers/camera/depth_registration.hpp"
#include "drivers/camera/rgbd_calibration.hpp"
#include "drivers/ports/camera_port.hpp"

namespace handover::drivers::camera {

struct FolderCameraCounters {
  std::uint64_t frames = 0;   // delivered
  std::uint64_t dropped = 0;  // missing from the recording (sequence gaps)
  std::uint64_t corrupt = 0;  // listed but not readable (skipped)
};

class FolderCamera final : public RgbdCameraPort {
 public:
  // Reads camera.cal and frames.csv (std::runtime_error naming the file, the line and what is
  // wrong). `paced`: grab() waits until the frame's recorded time has come (wall clock from the
  // first grab); otherwise frames come as fast as they are asked for.
  explicit FolderCamera(const std::string& folder, bool paced = true);

  // The next frame. False — frame.status and lastError() say why — for a frame that does not
  // read (Fault; the next grab() goes on with the next one) and at the end (Disconnected).
  bool grab(RgbdFrame& frame) override;

  std::size_t frameCount() const { return entries_.size(); }
  const FolderCameraCounters& counters() const { return counters_; }
  std::string lastError() const override { return lastError_; }
  std::uint64_t droppedFrames() const override { return counters_.dropped; }
  const RgbdCalibration& calibration() const { return registration_.calibration(); }

 private:
  struct Entry {
    std::uint32_t sequence = 0;
    double stamp = 0.0;
    std::string color, depth;  // paths
  };
  bool fail(RgbdFrame& frame, DeviceStatus status, std::string message);

  std::string folder_;
  bool paced_ = true;
  DepthRegistration registration_;
  std::vector<Entry> entries_;
  std::size_t next_ = 0;
  bool started_ = false;
  std::chrono::steady_clock::time_point wallStart_;
  FolderCameraCounters counters_;
  std::string lastError_;
};

class FrameFolderWriter {
 public:
  // Creates `folder` (and its parents); `depthUnit`: m per stored depth step (0.1 mm: depth up
  // to 6.5 m). Throws std::runtime_error naming the folder when it cannot be written.
  explicit FrameFolderWriter(const std::string& folder, double depthUnit = 1e-4);
  // Writes one frame (colour PNG, depth 16-bit PNG, a frames.csv line); the first frame's size
  // and intrinsics make camera.cal (depth aligned). Throws std::runtime_error naming the file.
  void append(const RgbdFrame& frame);
  std::size_t written() const { return written_; }

 private:
  std::string folder_;
  double depthUnit_;
  std::ofstream index_;
  std::size_t written_ = 0;
};

}  // namespace handover::drivers::camera
