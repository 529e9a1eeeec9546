// The SUNTouch host pipeline without a device: frame decoding, spike rejection, bias removal and
// the calibration file (linear and network), with the messages a malformed file gets.
#include <gtest/gtest.h>

#include <cmath>

#include "drivers/suntouch/fingertip_calibration.hpp"
#include "drivers/suntouch/taxel_frame.hpp"

namespace handover::drivers::suntouch {
namespace {

TaxelVolts uniform(double value) {
  TaxelVolts volts;
  volts.fill(value);
  return volts;
}

TEST(TaxelFrame, DecodesTwelveBitLittleEndianValuesToVolts) {
  std::array<std::uint8_t, kFrameBytes> bytes{};
  bytes[0] = 0xFF;  // taxel 0: 4095
  bytes[1] = 0x0F;
  bytes[2] = 0x00;  // taxel 1: 2048
  bytes[3] = 0x08;
  TaxelVolts volts{};
  ASSERT_EQ(decodeFrame(bytes, volts), FrameDecode::Ok);
  EXPECT_NEAR(volts[0], 4095 * 3.3 / 4096, 1e-12);
  EXPECT_NEAR(volts[1], 1.65, 1e-12);
  EXPECT_DOUBLE_EQ(volts[2], 0.0);
  bytes[1] = 0x1F;  // 0x1FFF: not a 12-bit value
  EXPECT_EQ(decodeFrame(bytes, volts), FrameDecode::OutOfRange);
  EXPECT_NEAR(volts[0], 4095 * 3.3 / 4096, 1e-12);  // untouched
  EXPECT_EQ(decodeFrame(std::span(bytes).first(49), volts), FrameDecode::WrongSize);
}

TEST(TaxelConditioner, DiscardsTenAveragesAHundredThenRemovesTheBias) {
  TaxelConditioner conditioner;   // the authors' 10 and 100
  for (int i = 0; i < 10; ++i) {  // discarded: 1.04 V must not enter the bias
    EXPECT_EQ(conditioner.step(uniform(1.04)), TaxelConditioner::Outcome::Biasing);
  }
  // The next 100 alternate 1.00 and 1.02 V (within the spike threshold): the bias is 1.01 V.
  for (int i = 0; i < 99; ++i) {
    EXPECT_EQ(conditioner.step(uniform(i % 2 == 0 ? 1.0 : 1.02)),
              TaxelConditioner::Outcome::Biasing)
        << i;
  }
  EXPECT_FALSE(conditioner.biased());
  ASSERT_EQ(conditioner.step(uniform(1.02)), TaxelConditioner::Outcome::Accepted);
  EXPECT_TRUE(conditioner.biased());
  EXPECT_NEAR(conditioner.bias()[7], 1.01, 1e-12);
  EXPECT_NEAR(conditioner.output()[7], 0.01, 1e-12);
  EXPECT_EQ(conditioner.step(uniform(1.03)), TaxelConditioner::Outcome::Accepted);
  EXPECT_NEAR(conditioner.output()[24], 0.02, 1e-12);
  // Again on request: the new resting level becomes zero.
  conditioner.requestBias();
  for (int i = 0; i < 110; ++i) conditioner.step(uniform(1.04));
  EXPECT_NEAR(conditioner.bias()[3], 1.04, 1e-12);
  EXPECT_NEAR(conditioner.output()[3], 0.0, 1e-12);
}

TEST(TaxelConditioner, ASpikeIsDroppedAndAStepIsTakenAfterFiveRejections) {
  TaxelConditionerParameters parameters;
  parameters.biasDiscard = 0;
  parameters.biasAverage = 1;
  TaxelConditioner conditioner(parameters);
  ASSERT_EQ(conditioner.step(uniform(1.0)), TaxelConditioner::Outcome::Accepted);
  TaxelVolts spike = uniform(1.0);
  spike[12] = 1.5;  // one taxel jumps 0.5 V for one frame
  EXPECT_EQ(conditioner.step(spike), TaxelConditioner::Outcome::Rejected);
  EXPECT_EQ(conditioner.step(uniform(1.01)), TaxelConditioner::Outcome::Accepted);
  EXPECT_NEAR(conditioner.output()[12], 0.01, 1e-12);
  // A step of 0.2 V that stays: five frames dropped, the sixth accepted.
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(conditioner.step(uniform(1.21)), TaxelConditioner::Outcome::Rejected) << i;
  }
  EXPECT_EQ(conditioner.step(uniform(1.21)), TaxelConditioner::Outcome::Accepted);
  EXPECT_NEAR(conditioner.output()[0], 0.21, 1e-12);
  EXPECT_EQ(conditioner.rejectedFrames(), 6);
  EXPECT_EQ(conditioner.acceptedAfterRejections(), 1);
}

// A spike while the bias is being taken is rejected — not a usable frame: the bias is not taken
// yet, and the driver publishes nothing but Stale until it is (suntouch_fingertips.cpp).
TEST(TaxelConditioner, ASpikeWhileBiasingIsNoUsableFrame) {
  TaxelConditioner conditioner;  // 10 discarded, 100 averaged
  for (int i = 0; i < 20; ++i) {
    ASSERT_EQ(conditioner.step(uniform(1.0)), TaxelConditioner::Outcome::Biasing) << i;
  }
  TaxelVolts spike = uniform(1.0);
  spike[3] = 1.4;
  EXPECT_EQ(conditioner.step(spike), TaxelConditioner::Outcome::Rejected);
  EXPECT_FALSE(conditioner.biased());
}

std::string linearFile(const std::string& fzRow = "") {
  std::string text =
      "# a hand-made linear calibration\n"
      "handover-studio fingertip-calibration 1\n"
      "finger left (serial 17)\n"
      "model linear\n";
  const char* names[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};
  for (int k = 0; k < 6; ++k) {
    text += std::string("row ") + names[k];
    if (k == 2 && !fzRow.empty()) {
      text += fzRow + "\n";
      continue;
    }
    for (int i = 0; i < kTaxels; ++i) text += (k == 2 || i == k) ? " 1" : " 0";
    text += k == 5 ? " 0.5\n" : " 0\n";
  }
  return text;
}

TEST(FingertipCalibration, ALinearFileMapsVoltsToTheWrench) {
  const FingertipCalibration calibration = FingertipCalibration::parse(linearFile(), "left.cal");
  EXPECT_EQ(calibration.model(), FingertipCalibration::Model::Linear);
  EXPECT_EQ(calibration.fingerName(), "left (serial 17)");
  TaxelVolts volts{};
  for (int i = 0; i < kTaxels; ++i) volts[i] = 0.01 * (i + 1);
  const core::Wrench wrench = calibration.evaluate(volts);
  EXPECT_NEAR(wrench.force.x(), 0.01, 1e-12);         // taxel 1
  EXPECT_NEAR(wrench.force.y(), 0.02, 1e-12);         // taxel 2
  EXPECT_NEAR(wrench.force.z(), 3.25, 1e-12);         // Σ 0.01·(1 … 25)
  EXPECT_NEAR(wrench.torque.z(), 0.06 + 0.5, 1e-12);  // taxel 6 and the offset
}

TEST(FingertipCalibration, ANetworkFileIsScaledEvaluatedAndScaledBack) {
  // One tanh unit reading taxel 1 only, then a linear layer: fz = tanh(scaled v1), others 0.
  std::string text =
      "handover-studio fingertip-calibration 1\nfinger right\nmodel network\ninput_min";
  for (int i = 0; i < kTaxels; ++i) text += " 0";
  text += "\ninput_max";
  for (int i = 0; i < kTaxels; ++i) text += " 2";
  text += "\nlayer tanh 1 25\nw";
  for (int i = 0; i < kTaxels; ++i) text += i == 0 ? " 1" : " 0";
  text += " 0\nlayer linear 6 1\nw 0 0\nw 0 0\nw 1 0\nw 0 0\nw 0 0\nw 0 0\n";
  text += "output_min -1 -1 -10 -1 -1 -1\noutput_max 1 1 10 1 1 1\n";
  const FingertipCalibration calibration = FingertipCalibration::parse(text, "right.cal");
  EXPECT_EQ(calibration.model(), FingertipCalibration::Model::Network);
  TaxelVolts volts{};
  volts[0] = 1.5;  // scaled: 2·1.5/2 − 1 = 0.5
  const core::Wrench wrench = calibration.evaluate(volts);
  EXPECT_NEAR(wrench.force.z(), -10.0 + 0.5 * (std::tanh(0.5) + 1.0) * 20.0, 1e-12);
  EXPECT_NEAR(wrench.force.x(), 0.0, 1e-12);  // y = 0 → the middle of [−1, 1]
}

void expectError(const std::string& text, const std::string& message) {
  try {
    FingertipCalibration::parse(text, "bad.cal");
    ADD_FAILURE() << "no error for: " << message;
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
  }
}

TEST(FingertipCalibration, AMalformedFileNamesTheLineAndWhatWasExpected) {
  expectError("hello\n", "bad.cal:1: not a fingertip calibration");
  expectError("handover-studio fingertip-calibration 2\n", "bad.cal:1: format version 2");
  expectError(linearFile(" 1 2 3"), "bad.cal:7: 'row' needs 26 numbers, found 3");
  std::string swapped = linearFile();
  swapped.replace(swapped.find("row fy"), 6, "row fz");
  expectError(swapped, "bad.cal:6: expected 'row fy' (rows fx fy fz tx ty tz in that order)");
  std::string word = linearFile();
  word.replace(word.find("row fx 1"), 8, "row fx one");
  expectError(word, "bad.cal:5: 'one' is not a finite number");
  expectError(linearFile() + "row extra\n", "bad.cal:11: unexpected 'row' after the calibration");
  expectError("handover-studio fingertip-calibration 1\nfinger f\nmodel linear\n",
              "the file ends where 'row' was expected");
  std::string network =
      "handover-studio fingertip-calibration 1\nfinger f\nmodel network\ninput_min";
  for (int i = 0; i < kTaxels; ++i) network += " 0";
  network += "\ninput_max";
  for (int i = 0; i < kTaxels; ++i) network += " 1";
  expectError(network + "\nlayer tanh 4 20\n",
              "bad.cal:6: this layer takes 25 inputs (the previous layer's outputs), it says 20");
}

TEST(FingertipCalibration, AMissingFileIsNamed) {
  try {
    FingertipCalibration::load("/nonexistent/left.cal");
    ADD_FAILURE();
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "/nonexistent/left.cal: cannot open the fingertip calibration file");
  }
}

}  // namespace
}  // namespace handover::drivers::suntouch
