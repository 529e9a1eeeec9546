// The two SUNTouch fingertips of one gripper behind the fingertip-sensor port: a driver thread
// per finger polls its serial line back to back (at most `maxRate`, ≈ 500 Hz on the sensor),
// decodes, rejects spikes, removes the bias, calibrates to the 6-D wrench and low-passes it at
// 50 Hz, then publishes through a triple buffer; the worker's tick only reads the newest pair.
// A finger whose bias is not yet taken reports Stale; an unplugged one Disconnected (the thread
// reopens it every `reopenInterval`, the bias it had is kept).
#pragma once

#include <atomic>
#include <mutex>
#include <string>
#include <thread>

#include "core/vision/triple_buffer.hpp"
#include "drivers/ports/fingertip_sensor_port.hpp"
#include "drivers/suntouch/fingertip_calibration.hpp"
#include "drivers/suntouch/serial_link.hpp"
#include "drivers/suntouch/taxel_frame.hpp"

namespace handover::drivers::suntouch {

struct SunTouchOptions {
  std::array<std::string, 2> devices;  // serial device per finger (finger 0, finger 1)
  double maxRate = 500.0;              // Hz, polls per finger at most
  double replyTimeout = 0.02;          // s for a frame after the poll byte
  double lowPassCutoff = 50.0;         // Hz, first-order on the wrench (0: none)
  double reopenInterval = 0.5;         // s between attempts to open an absent device
  TaxelConditionerParameters conditioning;
};

// What one finger's thread has counted (for the loop-health panel and the tests).
struct FingerCounters {
  long frames = 0;         // frames read
  long rejected = 0;       // dropped as spikes
  long forcedAccepts = 0;  // accepted after the maximum rejections in a row
  long corrupt = 0;        // not a frame of 25 12-bit values
  long timeouts = 0;
  long reopenings = 0;
  double rate = 0.0;  // Hz, frames over the last second
};

class SunTouchFingertips final : public FingertipSensorPort {
 public:
  SunTouchFingertips(SunTouchOptions options, std::array<FingertipCalibration, 2> calibrations);
  ~SunTouchFingertips() override;
  SunTouchFingertips(const SunTouchFingertips&) = delete;
  SunTouchFingertips& operator=(const SunTouchFingertips&) = delete;

  void start();
  void stop();
  // Takes both fingers' bias again from their next frames (nothing may touch them meanwhile).
  void requestBias();

  // FingertipSensorPort, from the tick: wait-free, no allocation.
  FingertipSample latest() const override;

  // Not for the tick (a lock): the newest problem of either finger, or of one finger.
  std::string lastError() const;
  std::string lastError(int finger) const;
  FingerCounters counters(int finger) const;

 private:
  // Plain numbers (the triple buffer wants a trivially copyable value; Eigen's are not).
  struct FingerSample {
    double stamp = 0.0;
    std::uint32_t sequence = 0;
    std::array<double, 6> wrench{};  // fx fy fz tx ty tz
    DeviceStatus status = DeviceStatus::Disconnected;
  };
  struct Finger {
    std::thread thread;
    mutable core::TripleBuffer<FingerSample> samples;
    std::atomic<bool> biasRequested{false};
    mutable std::mutex countersMutex;
    FingerCounters counters;
    std::string error;  // this finger's newest problem (under countersMutex)
  };

  void run(int index);
  void setError(int finger, const std::string& message);

  SunTouchOptions options_;
  std::array<FingertipCalibration, 2> calibrations_;
  std::array<Finger, 2> fingers_;
  std::atomic<bool> running_{false};
  mutable std::mutex errorMutex_;
  std::string lastError_;
};

}  // namespace handover::drivers::suntouch
