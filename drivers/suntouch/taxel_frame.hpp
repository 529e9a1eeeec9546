// One SUNTouch frame and what the host does with it before calibration
// (docs/protocols.md): 25 taxels (5 × 5), 12-bit values in two little-endian
// bytes each, volts = value × 3.3 / 4096; spike rejection (a taxel jumping more than 0.05 V from
// the last accepted frame drops the frame, the 6th such frame in a row is accepted); bias removal
// (discard 10 frames, average the next 100, again on request). Pure and allocation-free.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace handover::drivers::suntouch {

inline constexpr int kTaxels = 25;
inline constexpr std::size_t kFrameBytes = 2 * kTaxels;
inline constexpr std::uint8_t kPollByte = 'a';
inline constexpr double kVoltsPerCount = 3.3 / 4096.0;

using TaxelVolts = std::array<double, kTaxels>;

enum class FrameDecode : std::uint8_t { Ok, WrongSize, OutOfRange };
// A value above 4095 (the top four bits set) is not a 12-bit reading: the frame is corrupt.
FrameDecode decodeFrame(std::span<const std::uint8_t> bytes, TaxelVolts& volts);

struct TaxelConditionerParameters {
  double spikeThreshold = 0.05;   // V, a jump beyond this from the last accepted frame
  int acceptAfterRejections = 5;  // the frame after this many rejections in a row is accepted
  int biasDiscard = 10;           // frames dropped before the bias average
  int biasAverage = 100;          // frames averaged for the bias
};

class TaxelConditioner {
 public:
  enum class Outcome : std::uint8_t {
    Biasing,   // taking the bias: no output yet
    Rejected,  // a spike: frame dropped
    Accepted,  // output() holds the bias-free volts of this frame
  };

  explicit TaxelConditioner(TaxelConditionerParameters parameters = {});
  const TaxelConditionerParameters& parameters() const { return parameters_; }

  Outcome step(const TaxelVolts& volts);
  // Bias-free volts of the last accepted frame.
  const TaxelVolts& output() const { return output_; }
  const TaxelVolts& bias() const { return bias_; }
  bool biased() const { return biasCount_ >= parameters_.biasAverage; }
  // Takes the bias again from the next frames (discard, then average).
  void requestBias();

  long rejectedFrames() const { return rejected_; }
  long acceptedAfterRejections() const { return forcedAccepts_; }

 private:
  TaxelConditionerParameters parameters_;
  TaxelVolts lastAccepted_{};
  bool haveAccepted_ = false;
  int rejectionsInRow_ = 0;
  int biasSeen_ = 0;   // frames since the bias was requested
  int biasCount_ = 0;  // frames averaged so far
  TaxelVolts biasSum_{};
  TaxelVolts bias_{};
  TaxelVolts output_{};
  long rejected_ = 0;
  long forcedAccepts_ = 0;
};

}  // namespace handover::drivers::suntouch
