// The RGB-D calibration file (every mistake named with its line and what is allowed, the written
// text read back) and depth-to-colour registration: aligned depth unchanged, a baseline shifts a
// plane by f·t/z pixels, the nearer of two surfaces wins, nothing lands outside the image.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "drivers/camera/depth_registration.hpp"
#include "drivers/camera/rgbd_calibration.hpp"

namespace handover::drivers::camera {
namespace {

const char* kGood =
    "handover-studio rgbd-calibration 1\n"
    "# a D435-like pair\n"
    "color 64 48 60 60 32 24\n"
    "depth 64 48 50 50 31.5 23.5   # the depth imager\n"
    "depth_unit 0.001\n"
    "depth_to_color 1 0 0 0 1 0 0 0 1 0.015 0 0\n";

void expectError(const std::string& text, const std::string& message) {
  try {
    RgbdCalibration::parse(text, "cam.cal");
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
  }
}

TEST(RgbdCalibration, ReadsTheFormatAndWritesItBack) {
  const RgbdCalibration c = RgbdCalibration::parse(kGood, "cam.cal");
  EXPECT_EQ(c.color.width, 64);
  EXPECT_DOUBLE_EQ(c.depth.cx, 31.5);
  EXPECT_FALSE(c.depthAligned);
  EXPECT_DOUBLE_EQ(c.depthUnit, 0.001);
  EXPECT_DOUBLE_EQ(c.depthToColorTranslation.x(), 0.015);
  const RgbdCalibration again = RgbdCalibration::parse(c.format(), "again");
  EXPECT_EQ(again.format(), c.format());
  EXPECT_TRUE(RgbdCalibration::parse("handover-studio rgbd-calibration 1\ncolor 64 48 60 60 32 24\n"
                                     "depth aligned\ndepth_unit 0.0001\n",
                                     "aligned.cal")
                  .depthAligned);
}

TEST(RgbdCalibration, EveryMistakeIsNamedWithItsLine) {
  expectError("", "cam.cal:1: empty");
  expectError("handover-studio rgbd-calibration 2\n",
              "cam.cal:1: 'handover-studio rgbd-calibration 2' is not");
  // kGood with `length` characters at the first `at` replaced by `with`.
  const auto edited = [](const char* at, std::size_t length, const char* with) {
    std::string text = kGood;
    return text.replace(text.find(at), length, with);
  };
  expectError(edited("color 64", 8, "color 6x"),
              "cam.cal:3: '6x' in 'color' is not a finite number");
  expectError(edited("50 50", 2, "-5"), "cam.cal:4: 'depth': the focal lengths must be > 0");
  expectError(edited("0.001", 5, "2.000"),
              "cam.cal:5: depth_unit is metres per raw step in (0, 0.1]");
  expectError(edited("1 0 0 0 1", 9, "2 0 0 0 1"),
              "cam.cal:6: depth_to_color: the 3 × 3 part is not a rotation");
  expectError(edited("0.015 0 0", 9, "0.015 0"),
              "cam.cal:6: 'depth_to_color' takes 12 numbers, found 11");
  expectError(
      std::string(kGood) + "exposure 3\n",
      "cam.cal:7: unknown item 'exposure' (allowed: color, depth, depth_unit, depth_to_color)");
  const std::string text = kGood;
  expectError(text.substr(0, text.find("depth_to_color")),
              "no 'depth_to_color' line (needed unless 'depth aligned')");
}

std::vector<std::uint16_t> plane(const PinholeIntrinsics& k, std::uint16_t steps) {
  return std::vector<std::uint16_t>(static_cast<std::size_t>(k.width * k.height), steps);
}

TEST(DepthRegistration, AlignedDepthIsOnlyScaled) {
  const RgbdCalibration c = RgbdCalibration::parse(
      "handover-studio rgbd-calibration 1\ncolor 64 48 60 60 32 24\ndepth aligned\n"
      "depth_unit 0.0001\n",
      "aligned.cal");
  std::vector<std::uint16_t> raw = plane(c.color, 5000);
  raw[10] = 0;
  vpImage<float> out;
  DepthRegistration(c).apply(raw.data(), out);
  ASSERT_EQ(out.getWidth(), 64u);
  EXPECT_FLOAT_EQ(out[0][0], 0.5f);
  EXPECT_FLOAT_EQ(out[0][10], 0.0f);  // no depth stays no depth
}

TEST(DepthRegistration, ABaselineShiftsAPlaneByFocalTimesBaselineOverDepth) {
  RgbdCalibration c = RgbdCalibration::parse(kGood, "cam.cal");
  c.depth = c.color;  // same imager geometry: only the 15 mm baseline moves the points
  const std::vector<std::uint16_t> raw = plane(c.depth, 450);  // 0.45 m
  vpImage<float> out;
  DepthRegistration(c).apply(raw.data(), out);
  // p_color = p_depth + (0.015, 0, 0): u shifts by fx·0.015/0.45 = 2 pixels to the right.
  for (unsigned v = 0; v < 48; ++v) {
    EXPECT_FLOAT_EQ(out[v][0], 0.0f) << v;  // nothing lands on the first two columns
    EXPECT_FLOAT_EQ(out[v][1], 0.0f) << v;
    EXPECT_NEAR(out[v][2], 0.45f, 1e-6f) << v;
    EXPECT_NEAR(out[v][63], 0.45f, 1e-6f) << v;
  }
}

TEST(DepthRegistration, TheNearerSurfaceWins) {
  RgbdCalibration c = RgbdCalibration::parse(kGood, "cam.cal");
  c.depth = c.color;
  c.depthToColorTranslation = Eigen::Vector3d(0.06, 0.0, 0.0);
  // A far wall at 1.2 m (shift 3 px) and, in columns 20–29, a near box at 0.3 m (shift 12 px):
  // the box's points land on columns 32–41, over the wall's points from columns 29–38.
  std::vector<std::uint16_t> raw = plane(c.depth, 1200);
  for (int v = 0; v < 48; ++v) {
    for (int u = 20; u < 30; ++u) raw[static_cast<std::size_t>(v * 64 + u)] = 300;
  }
  vpImage<float> out;
  DepthRegistration(c).apply(raw.data(), out);
  for (unsigned u = 32; u < 42; ++u) EXPECT_NEAR(out[24][u], 0.3f, 1e-6f) << u;
  EXPECT_NEAR(out[24][45], 1.2f, 1e-6f);
  // The wall behind the box, seen from the colour camera: a hole (no depth), not the box.
  EXPECT_FLOAT_EQ(out[24][24], 0.0f);
}

}  // namespace
}  // namespace handover::drivers::camera
