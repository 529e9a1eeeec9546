// SUNTouch frame decoding, spike rejection and bias removal (taxel_frame.hpp).
#include "drivers/suntouch/taxel_frame.hpp"

#include <cmath>

namespace handover::drivers::suntouch {

FrameDecode decodeFrame(std::span<const std::uint8_t> bytes, TaxelVolts& volts) {
  if (bytes.size() != kFrameBytes) return FrameDecode::WrongSize;
  TaxelVolts decoded{};
  for (int i = 0; i < kTaxels; ++i) {
    const unsigned value = bytes[2 * i] | (static_cast<unsigned>(bytes[2 * i + 1]) << 8);
    if (value > 4095u) return FrameDecode::OutOfRange;
    decoded[i] = value * kVoltsPerCount;
  }
  volts = decoded;
  return FrameDecode::Ok;
}

TaxelConditioner::TaxelConditioner(TaxelConditionerParameters parameters)
    : parameters_(parameters) {}

void TaxelConditioner::requestBias() {
  biasSeen_ = 0;
  biasCount_ = 0;
  biasSum_.fill(0.0);
}

TaxelConditioner::Outcome TaxelConditioner::step(const TaxelVolts& volts) {
  // Spike rejection against the last accepted frame (also while biasing: a spike must not
  // enter the bias).
  if (haveAccepted_) {
    bool spike = false;
    for (int i = 0; i < kTaxels && !spike; ++i) {
      spike = std::abs(volts[i] - lastAccepted_[i]) > parameters_.spikeThreshold;
    }
    if (spike && rejectionsInRow_ < parameters_.acceptAfterRejections) {
      ++rejectionsInRow_;
      ++rejected_;
      return Outcome::Rejected;
    }
    if (spike) ++forcedAccepts_;  // a real step: the signal stayed away for that many frames
  }
  rejectionsInRow_ = 0;
  lastAccepted_ = volts;
  haveAccepted_ = true;

  if (!biased()) {
    if (biasSeen_++ < parameters_.biasDiscard) return Outcome::Biasing;
    for (int i = 0; i < kTaxels; ++i) biasSum_[i] += volts[i];
    if (++biasCount_ < parameters_.biasAverage) return Outcome::Biasing;
    for (int i = 0; i < kTaxels; ++i) bias_[i] = biasSum_[i] / biasCount_;
  }
  for (int i = 0; i < kTaxels; ++i) output_[i] = volts[i] - bias_[i];
  return Outcome::Accepted;
}

}  // namespace handover::drivers::suntouch
