// Port of an eye-in-hand RGB-D camera (RealSense D435i-class, or the simulated camera): colour
// and aligned depth images with intrinsics and a timestamp. Read by the vision thread, never by
// the worker's tick; grab() fills caller-owned images so steady-state frames do not allocate.
#pragma once

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <cstdint>
#include <string>

#include "drivers/ports/device_status.hpp"

namespace handover::drivers {

struct RgbdFrame {
  double stamp = 0.0;  // s
  std::uint32_t sequence = 0;
  vpImage<vpRGBa> color;
  vpImage<float> depth;           // m along the optical axis, aligned to colour; 0 = no depth
  vpCameraParameters intrinsics;  // pinhole, no distortion
  DeviceStatus status = DeviceStatus::Ok;
};

class RgbdCameraPort {
 public:
  virtual ~RgbdCameraPort() = default;
  // Blocks until the next frame (or the port's timeout) and fills `frame`; false on timeout or
  // a device fault (frame.status says which).
  virtual bool grab(RgbdFrame& frame) = 0;
  // Why the last grab() failed, naming the device or file ("" when it did not fail or the port
  // has nothing to say). Read by the thread that calls grab().
  virtual std::string lastError() const { return {}; }
  // Frames the source lost before they reached the port (a recording's sequence gaps); 0 where
  // the port cannot tell.
  virtual std::uint64_t droppedFrames() const { return 0; }
};

}  // namespace handover::drivers
