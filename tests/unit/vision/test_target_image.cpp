// Tests of the target image files: the generated targets load and match the camera; invalid
// files fail with a message that names the file, what is wrong and what is allowed.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "vision_scene.hpp"

namespace {

using namespace handover;

std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "handover_vision_tests";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::vector<char> readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeAll(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Expects loadTargetImage to throw with every fragment in the message.
void expectLoadError(const std::string& path, const std::vector<std::string>& fragments,
                     const std::optional<core::TargetExpectation>& expected = std::nullopt) {
  try {
    core::loadTargetImage(path, expected);
    ADD_FAILURE() << "no error for " << path;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    for (const auto& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << what;
  }
}

TEST(TargetImage, GeneratedTargetsMatchTheSimulatedCamera) {
  for (const auto& o : drivers::simObjectCatalog()) {
    drivers::SimRgbdCamera camera(o.object);
    core::TargetExpectation expect{camera.config().width, camera.config().height,
                                   camera.intrinsics(), 1e-6};
    const core::TargetImage t = core::loadTargetImage(test::targetPath(o.object.id), expect);
    EXPECT_EQ(t.color.getWidth(), camera.config().width);
    EXPECT_EQ(t.depth.getHeight(), camera.config().height);
    // The centre of the grasp view is on the front face, 0.25 − 0.03 m away.
    EXPECT_NEAR(t.depth[t.depth.getHeight() / 2][t.depth.getWidth() / 2], 0.22, 0.003);
  }
}

TEST(TargetImage, SaveLoadRoundTrip) {
  core::TargetImage t;
  t.color.resize(80, 100, vpRGBa(10, 20, 30, 255));
  t.depth.resize(80, 100, 0.5f);
  t.depth[3][4] = 0.0f;
  t.color[5][6] = vpRGBa(200, 100, 50, 255);
  t.intrinsics.initPersProjWithoutDistortion(90.0, 91.0, 49.5, 39.5);
  const std::string path = tempPath("roundtrip.hvt");
  core::saveTargetImage(path, t);
  const core::TargetImage r = core::loadTargetImage(path);
  EXPECT_EQ(r.color[5][6].R, 200);
  EXPECT_EQ(r.color[5][6].G, 100);
  EXPECT_EQ(r.color[5][6].B, 50);
  EXPECT_EQ(r.depth[3][4], 0.0f);
  EXPECT_NEAR(r.depth[0][0], 0.5f, 1e-4f);  // 0.1 mm steps
  EXPECT_DOUBLE_EQ(r.intrinsics.get_py(), 91.0);
}

TEST(TargetImage, LoadErrorsNameFileProblemAndAllowedValues) {
  expectLoadError(tempPath("does_not_exist.hvt"), {"cannot be opened", ".hvt"});

  const std::string good = test::targetPath("box_textured");
  std::vector<char> bytes = readAll(good);
  ASSERT_GT(bytes.size(), 100u);

  auto badMagic = bytes;
  badMagic[0] = 'X';
  writeAll(tempPath("bad_magic.hvt"), badMagic);
  expectLoadError(tempPath("bad_magic.hvt"), {"magic", "HVTARGET"});

  auto truncated = bytes;
  truncated.resize(truncated.size() - 10);
  writeAll(tempPath("truncated.hvt"), truncated);
  expectLoadError(tempPath("truncated.hvt"), {"truncated", "320x240"});

  auto tiny = bytes;
  const std::uint32_t w = 8;
  std::memcpy(tiny.data() + 12, &w, sizeof(w));  // width field
  writeAll(tempPath("tiny.hvt"), tiny);
  expectLoadError(tempPath("tiny.hvt"), {"8x240", "allowed: 64..4096"});

  auto badFocal = bytes;
  const double px = -5.0;
  std::memcpy(badFocal.data() + 24, &px, sizeof(px));  // px field
  writeAll(tempPath("bad_focal.hvt"), badFocal);
  expectLoadError(tempPath("bad_focal.hvt"), {"px=-5", "allowed: finite and >= 1"});

  core::TargetExpectation wrongSize{640, 480, std::nullopt, 1e-3};
  expectLoadError(good, {"320x240", "640x480", "allowed: the camera's size"}, wrongSize);

  vpCameraParameters other;
  other.initPersProjWithoutDistortion(500.0, 500.0, 159.5, 119.5);
  core::TargetExpectation wrongIntrinsics{320, 240, other, 1e-3};
  expectLoadError(good, {"intrinsics", "px=500", "allowed: equal within"}, wrongIntrinsics);
}

}  // namespace
