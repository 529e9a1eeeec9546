// The SUNTouch driver on real pseudo-terminals, each served by a stand-in fingertip process
// (suntouch-peer): poll/read framing with short reads, bias, spike rejection, a load step taken
// after five rejections, corrupt frames, calibration, the rate cap, a bias on request and
// unplugging.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "allocation_counter.hpp"
#include "build_paths.hpp"
#include "drivers/suntouch/suntouch_fingertips.hpp"
#include "peer_process.hpp"

namespace handover::drivers::suntouch {
namespace {

using handover::testing::eventually;
using handover::testing::PeerProcess;

PeerProcess startFingertip(std::vector<std::string> arguments = {}) {
  return PeerProcess(handover::testing::buildSunTouchPeerBinary(), arguments);
}

// fz = Σ volts (every taxel weighs 1 N/V), fx = taxel 1's volts: the peer's load pattern then
// gives known figures.
FingertipCalibration sumCalibration() {
  Eigen::Matrix<double, 6, kTaxels> coefficients = Eigen::Matrix<double, 6, kTaxels>::Zero();
  coefficients.row(2).setOnes();
  coefficients(0, 0) = 1.0;
  return FingertipCalibration::linear(coefficients, Eigen::Matrix<double, 6, 1>::Zero());
}

// The peer's load: taxel i gains 40·(i % 5 + 1) counts → Σ = 5 · 40 · 15 counts.
constexpr double kLoadFz = 5 * 40 * 15 * 3.3 / 4096.0;
constexpr double kLoadFx = 40 * 3.3 / 4096.0;

SunTouchOptions optionsFor(const PeerProcess& first, const PeerProcess& second) {
  SunTouchOptions options;
  options.devices = {first.device(), second.device()};
  options.replyTimeout = 0.5;  // generous: beside other tests on two cores
  return options;
}

TEST(SunTouchDriver, BiasSpikesShortReadsAndCalibrationGiveTheLoadsWrench) {
  PeerProcess left = startFingertip({"--load-after", "300", "--spike-every", "37"});
  PeerProcess right =
      startFingertip({"--load-after", "300", "--short-reads", "--corrupt-every", "23"});
  ASSERT_FALSE(left.device().empty());
  ASSERT_FALSE(right.device().empty());
  SunTouchFingertips sensors(optionsFor(left, right), {sumCalibration(), sumCalibration()});
  EXPECT_EQ(sensors.latest().status, DeviceStatus::Disconnected);  // nothing read yet
  sensors.start();
  // Bias first (110 frames, Stale), then the resting pattern reads as no load.
  ASSERT_TRUE(eventually([&] { return sensors.latest().status == DeviceStatus::Ok; }))
      << sensors.lastError();
  EXPECT_NEAR(sensors.latest().fingers[0].force.z(), 0.0, 1e-9);
  // After poll 300 the load: five frames rejected as a jump, then taken and low-passed.
  ASSERT_TRUE(eventually([&] {
    const FingertipSample sample = sensors.latest();
    return std::abs(sample.fingers[0].force.z() - kLoadFz) < 1e-6 &&
           std::abs(sample.fingers[1].force.z() - kLoadFz) < 1e-6;
  })) << sensors.lastError();
  // Spikes keep coming every 37 frames and never reach the output.
  const long rejectedBefore = sensors.counters(0).rejected;
  for (int i = 0; i < 200; ++i) {
    const FingertipSample sample = sensors.latest();
    ASSERT_NEAR(sample.fingers[0].force.z(), kLoadFz, 1e-6) << i;
    ASSERT_NEAR(sample.fingers[0].force.x(), kLoadFx, 1e-6) << i;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const FingerCounters left_ = sensors.counters(0), right_ = sensors.counters(1);
  EXPECT_GT(left_.rejected, rejectedBefore);             // spikes while we watched
  EXPECT_GE(left_.rejected, left_.frames / 37 - 1 + 5);  // every spike, and the step's five
  EXPECT_EQ(left_.forcedAccepts, 1);                     // the load step, once
  EXPECT_EQ(left_.corrupt, 0);
  EXPECT_GT(right_.corrupt, 0);  // frames with a 16-bit value, dropped
  EXPECT_EQ(right_.forcedAccepts, 1);
  EXPECT_EQ(right_.timeouts, 0);  // the short pieces were put together
  // Polled no faster than the sensor's 500 Hz (the peer itself could answer far faster).
  EXPECT_GT(left_.rate, 0.0);
  EXPECT_LE(left_.rate, 510.0);
  EXPECT_LE(right_.rate, 510.0);
}

TEST(SunTouchDriver, ABiasOnRequestMakesTheCurrentLoadZero) {
  PeerProcess left = startFingertip({"--load-after", "0"});
  PeerProcess right = startFingertip({"--load-after", "0"});
  SunTouchFingertips sensors(optionsFor(left, right), {sumCalibration(), sumCalibration()});
  sensors.start();
  ASSERT_TRUE(eventually([&] { return sensors.latest().status == DeviceStatus::Ok; }));
  EXPECT_NEAR(sensors.latest().fingers[1].force.z(), 0.0, 1e-9);  // the load was the bias
  sensors.requestBias();
  ASSERT_TRUE(eventually([&] { return sensors.latest().status == DeviceStatus::Stale; }));
  EXPECT_TRUE(eventually([&] { return sensors.latest().status == DeviceStatus::Ok; }));
}

TEST(SunTouchDriver, AnUnpluggedFingertipIsReportedByItsDevice) {
  PeerProcess left = startFingertip({"--unplug-after", "400"});
  PeerProcess right = startFingertip();
  SunTouchFingertips sensors(optionsFor(left, right), {sumCalibration(), sumCalibration()});
  sensors.start();
  ASSERT_TRUE(eventually([&] { return sensors.latest().status == DeviceStatus::Ok; }));
  ASSERT_TRUE(eventually([&] { return sensors.latest().status == DeviceStatus::Disconnected; }));
  EXPECT_NE(sensors.lastError().find("fingertip sensor " + left.device()), std::string::npos)
      << sensors.lastError();
  // The other finger goes on reading.
  const long frames = sensors.counters(1).frames;
  EXPECT_TRUE(eventually([&] { return sensors.counters(1).frames > frames + 50; }));
}

TEST(SunTouchDriver, AMissingDeviceIsNamed) {
  PeerProcess right = startFingertip();
  SunTouchOptions options;
  options.devices = {"/dev/handover-no-such-fingertip", right.device()};
  SunTouchFingertips sensors(options, {sumCalibration(), sumCalibration()});
  sensors.start();
  ASSERT_TRUE(eventually([&] { return !sensors.lastError().empty(); }));
  EXPECT_EQ(sensors.lastError(),
            "fingertip sensor /dev/handover-no-such-fingertip: cannot open (No such file or "
            "directory)");
  EXPECT_EQ(sensors.latest().status, DeviceStatus::Disconnected);
}

TEST(SunTouchDriver, TheTicksSideNeitherAllocatesNorBlocks) {
  PeerProcess left = startFingertip();
  PeerProcess right = startFingertip();
  SunTouchFingertips sensors(optionsFor(left, right), {sumCalibration(), sumCalibration()});
  sensors.start();
  ASSERT_TRUE(eventually([&] { return sensors.latest().status == DeviceStatus::Ok; }));
  const long before = handover::testing::allocationCountOnThisThread();
  std::uint32_t sequences = 0;
  for (int i = 0; i < 5000; ++i) sequences += sensors.latest().sequence;
  EXPECT_EQ(handover::testing::allocationCountOnThisThread(), before);
  EXPECT_GT(sequences, 0u);
}

}  // namespace
}  // namespace handover::drivers::suntouch
