// The simulated fingertip force/torque sensors of one gripper: sampled at their own rate from the
// true contact loads, with delay, bias, Gaussian noise, quantisation, optional spikes and
// dropouts, all from the scenario. Implements the FingertipSensorPort.
#pragma once

#include <array>
#include <vector>

#include "drivers/ports/fingertip_sensor_port.hpp"
#include "drivers/sim/sim_random.hpp"

namespace handover::drivers::sim {

struct FingertipSensorParameters {
  double rate = 500.0;   // Hz
  double delay = 0.002;  // s from contact to sample
  // N, standard deviation per force component: 0.125 makes the mean error of the force vector
  // 1.596·σ = 0.2 N, the paper's "mean error on the measured force" (§4.1).
  double forceNoise = 0.125;
  double torqueNoise = 2e-4;        // N·m, per torque component
  double forceBias = 0.0;           // N, standard deviation of a constant bias drawn per component
  double torqueBias = 0.0;          // N·m
  double forceResolution = 0.01;    // N, quantisation step (0: none)
  double torqueResolution = 1e-5;   // N·m
  double spikeProbability = 0.0;    // per sample
  double spikeMagnitude = 2.0;      // N (torque spikes scaled by 1e-2 m)
  double dropoutProbability = 0.0;  // per sample: the sample never arrives
  // The sensor's range as its controller knows it (0: 2.5 times the gripper's force limit, and
  // that at a 2 cm lever): a sample beyond is a fault (drivers/ports/sample_check.hpp).
  double forceRange = 0.0;   // N
  double torqueRange = 0.0;  // N·m
};

class FingertipSensorModel : public FingertipSensorPort {
 public:
  // `historyStep` is the plant step: true loads are kept at that resolution for the delay.
  FingertipSensorModel(const FingertipSensorParameters& parameters, double historyStep,
                       std::uint64_t seed, std::uint64_t stream);

  FingertipSample latest() const override { return latest_; }

  // Record the true fingertip wrenches at time t (call every plant step); samples fall due at
  // multiples of 1/rate.
  void record(double t, const std::array<core::Wrench, 2>& truth);
  void setStatus(DeviceStatus status) { status_ = status; }

  std::uint32_t samplesTaken() const { return taken_; }
  std::uint32_t samplesDropped() const { return dropped_; }
  const std::array<core::Wrench, 2>& bias() const { return bias_; }

 private:
  double quantise(double value, double step) const;
  core::Wrench corrupt(const core::Wrench& truth, int finger);

  FingertipSensorParameters parameters_;
  SimRandom random_;
  std::vector<std::array<core::Wrench, 2>> history_;  // ring of true loads, one per plant step
  std::size_t head_ = 0;
  std::size_t recorded_ = 0;
  std::size_t delaySteps_ = 0;
  double nextSample_ = 0.0;
  std::array<core::Wrench, 2> bias_{};
  FingertipSample latest_;
  DeviceStatus status_ = DeviceStatus::Ok;
  std::uint32_t taken_ = 0;
  std::uint32_t dropped_ = 0;
};

}  // namespace handover::drivers::sim
