// SUNTouch driver threads: poll, decode, condition, calibrate, low-pass, publish
// (suntouch_fingertips.hpp).
#include "drivers/suntouch/suntouch_fingertips.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace handover::drivers::suntouch {
namespace {

double clockSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int severity(DeviceStatus status) {
  switch (status) {
    case DeviceStatus::Ok:
      return 0;
    case DeviceStatus::Stale:
      return 1;
    case DeviceStatus::Fault:
      return 2;
    case DeviceStatus::Disconnected:
      return 3;
  }
  return 3;
}

}  // namespace

SunTouchFingertips::SunTouchFingertips(SunTouchOptions options,
                                       std::array<FingertipCalibration, 2> calibrations)
    : options_(std::move(options)), calibrations_(std::move(calibrations)) {
  for (Finger& finger : fingers_) finger.samples.publish(FingerSample{});
}

SunTouchFingertips::~SunTouchFingertips() {
  stop();
}

void SunTouchFingertips::start() {
  if (running_.exchange(true)) return;
  for (int i = 0; i < 2; ++i) fingers_[i].thread = std::thread([this, i] { run(i); });
}

void SunTouchFingertips::stop() {
  if (!running_.exchange(false)) return;
  for (Finger& finger : fingers_) {
    if (finger.thread.joinable()) finger.thread.join();
  }
}

void SunTouchFingertips::requestBias() {
  for (Finger& finger : fingers_) finger.biasRequested.store(true);
}

FingertipSample SunTouchFingertips::latest() const {
  FingertipSample sample;
  const FingerSample& first = fingers_[0].samples.readLatest();
  const FingerSample& second = fingers_[1].samples.readLatest();
  sample.stamp = std::min(first.stamp, second.stamp);
  sample.sequence = first.sequence + second.sequence;  // changes when either finger has news
  const auto wrench = [](const std::array<double, 6>& w) {
    core::Wrench out;
    out.force = Eigen::Vector3d(w[0], w[1], w[2]);
    out.torque = Eigen::Vector3d(w[3], w[4], w[5]);
    return out;
  };
  sample.fingers = {wrench(first.wrench), wrench(second.wrench)};
  sample.status = severity(first.status) >= severity(second.status) ? first.status : second.status;
  return sample;
}

std::string SunTouchFingertips::lastError() const {
  const std::lock_guard<std::mutex> lock(errorMutex_);
  return lastError_;
}

FingerCounters SunTouchFingertips::counters(int finger) const {
  const std::lock_guard<std::mutex> lock(fingers_[finger].countersMutex);
  return fingers_[finger].counters;
}

std::string SunTouchFingertips::lastError(int finger) const {
  const std::lock_guard<std::mutex> lock(fingers_[finger].countersMutex);
  return fingers_[finger].error;
}

void SunTouchFingertips::setError(int finger, const std::string& message) {
  {
    const std::lock_guard<std::mutex> lock(fingers_[finger].countersMutex);
    fingers_[finger].error = message;
  }
  const std::lock_guard<std::mutex> lock(errorMutex_);
  lastError_ = message;
}

void SunTouchFingertips::run(int index) {
  Finger& finger = fingers_[index];
  const FingertipCalibration& calibration = calibrations_[index];
  const std::string& device = options_.devices[index];
  SerialLink link;
  TaxelConditioner conditioner(options_.conditioning);
  std::array<std::uint8_t, kFrameBytes> bytes{};
  TaxelVolts volts{};
  FingerSample sample;
  FingerCounters counts;
  bool filterStarted = false;
  double lastFrameTime = 0.0, nextOpen = 0.0, rateWindowStart = clockSeconds();
  long rateWindowFrames = 0;
  const auto minimumPeriod = std::chrono::duration<double>(1.0 / std::max(options_.maxRate, 1.0));
  auto nextPoll = std::chrono::steady_clock::now();
  std::string error;

  const auto publishStatus = [&](DeviceStatus status) {
    sample.status = status;
    finger.samples.publish(sample);
  };
  const auto storeCounters = [&] {
    counts.rejected = conditioner.rejectedFrames();
    counts.forcedAccepts = conditioner.acceptedAfterRejections();
    const std::lock_guard<std::mutex> lock(finger.countersMutex);
    finger.counters = counts;
  };

  while (running_.load(std::memory_order_relaxed)) {
    if (!link.isOpen()) {
      if (clockSeconds() >= nextOpen) {
        nextOpen = clockSeconds() + options_.reopenInterval;
        if (link.open(device, error)) {
          ++counts.reopenings;
          filterStarted = false;
        } else {
          setError(index, error);
          publishStatus(DeviceStatus::Disconnected);
        }
      }
      if (!link.isOpen()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        continue;
      }
    }
    if (finger.biasRequested.exchange(false)) conditioner.requestBias();
    std::this_thread::sleep_until(nextPoll);
    nextPoll = std::chrono::steady_clock::now() +
               std::chrono::duration_cast<std::chrono::steady_clock::duration>(minimumPeriod);
    const SerialLink::Read read = link.pollFrame(bytes, options_.replyTimeout, error);
    if (read == SerialLink::Read::Disconnected) {
      setError(index, error);
      publishStatus(DeviceStatus::Disconnected);
      storeCounters();
      continue;
    }
    if (read == SerialLink::Read::Timeout) {
      ++counts.timeouts;
      storeCounters();
      continue;  // the tick sees the sequence stand still: a stale sample
    }
    ++counts.frames;
    ++rateWindowFrames;
    const double now = clockSeconds();
    if (now - rateWindowStart >= 1.0) {
      counts.rate = rateWindowFrames / (now - rateWindowStart);
      rateWindowStart = now;
      rateWindowFrames = 0;
    }
    if (decodeFrame(bytes, volts) != FrameDecode::Ok) {
      ++counts.corrupt;
      storeCounters();
      continue;
    }
    const TaxelConditioner::Outcome outcome = conditioner.step(volts);
    storeCounters();
    // A rejected frame holds the last accepted one (the spike filter's output), published as
    // this frame's sample: the finger is alive, and a load step the filter holds for its five
    // frames (10 ms at 500 Hz) must not look like a silent sensor to the controller's watchdog.
    // Not usable until the bias is taken (a spike while biasing is rejected, not accepted).
    if (outcome == TaxelConditioner::Outcome::Biasing || !conditioner.biased()) {
      publishStatus(DeviceStatus::Stale);
      continue;
    }
    const core::Wrench measured = calibration.evaluate(conditioner.output());
    const std::array<double, 6> wrench{measured.force.x(),  measured.force.y(),
                                       measured.force.z(),  measured.torque.x(),
                                       measured.torque.y(), measured.torque.z()};
    // First-order low-pass at the cutoff, with the measured frame interval.
    if (!filterStarted || !(options_.lowPassCutoff > 0.0)) {
      sample.wrench = wrench;
      filterStarted = true;
    } else {
      const double dt = std::clamp(now - lastFrameTime, 1e-4, 0.1);
      const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * options_.lowPassCutoff * dt);
      for (int k = 0; k < 6; ++k) sample.wrench[k] += alpha * (wrench[k] - sample.wrench[k]);
    }
    lastFrameTime = now;
    sample.stamp = now;
    ++sample.sequence;
    publishStatus(DeviceStatus::Ok);
  }
}

}  // namespace handover::drivers::suntouch
