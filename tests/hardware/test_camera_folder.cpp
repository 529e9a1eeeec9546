// The RGB-D camera ports without a camera: frames of the simulated eye-in-hand camera written to
// a folder and played back through FolderCamera give the vision pipeline the same answers as the
// frames themselves (it runs unchanged on the port); the recording's drops, a frame that does
// not read and the end are reported with the file's name; a frame index with a mistake is named
// with its line; a V4L2 device that is absent or not a camera is named and reported Disconnected.
#include <gtest/gtest.h>

#include <QTemporaryDir>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "drivers/camera/frame_folder.hpp"
#include "drivers/camera/uvc_rgbd_camera.hpp"
#include "vision_scene.hpp"

namespace handover::drivers::camera {
namespace {

constexpr int kFrames = 24;

// The box held still in front of the camera, then moved 2 mm sideways per frame.
vpHomogeneousMatrix objectPose(int k) {
  vpHomogeneousMatrix wMo;
  wMo[0][3] = k < 6 ? 0.0 : 0.002 * (k - 6);
  return wMo;
}

std::vector<RgbdFrame> renderFrames() {
  drivers::SimRgbdCamera camera(drivers::simObject("box_textured").object);
  vpColVector axis(3);
  axis[1] = 1.0;
  const vpHomogeneousMatrix wMc = test::orbitPose(0.36, 10.0, axis).inverse();
  std::vector<RgbdFrame> frames(kFrames);
  for (int k = 0; k < kFrames; ++k) {
    camera.setPoses(wMc, objectPose(k), k / 30.0);
    EXPECT_TRUE(camera.grab(frames[static_cast<std::size_t>(k)]));
    frames[static_cast<std::size_t>(k)].sequence = static_cast<std::uint32_t>(k);
  }
  return frames;
}

std::string writeFolder(const QTemporaryDir& dir, const std::vector<RgbdFrame>& frames) {
  const std::string folder = dir.filePath(QStringLiteral("frames")).toStdString();
  FrameFolderWriter writer(folder);
  for (const RgbdFrame& frame : frames) writer.append(frame);
  EXPECT_EQ(writer.written(), frames.size());
  return folder;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::trunc) << text;
}

TEST(FolderCamera, TheVisionPipelineAnswersTheSameOnRecordedFrames) {
  const std::vector<RgbdFrame> frames = renderFrames();
  QTemporaryDir dir;
  FolderCamera camera(writeFolder(dir, frames), /*paced=*/false);
  ASSERT_EQ(camera.frameCount(), frames.size());
  const core::TargetImage target = core::loadTargetImage(test::targetPath("box_textured"));
  core::VisionPipeline direct, recorded;
  direct.setTarget(target);
  recorded.setTarget(target);
  RgbdFrame played;
  int servoing = 0;
  for (int k = 0; k < kFrames; ++k) {
    const RgbdFrame& original = frames[static_cast<std::size_t>(k)];
    ASSERT_TRUE(camera.grab(played)) << camera.lastError();
    EXPECT_EQ(played.status, DeviceStatus::Ok);
    EXPECT_EQ(played.sequence, original.sequence);
    EXPECT_NEAR(played.stamp, original.stamp, 1e-6);
    EXPECT_DOUBLE_EQ(played.intrinsics.get_px(), original.intrinsics.get_px());
    EXPECT_TRUE(played.color == original.color) << "frame " << k;  // lossless
    const core::VisionOutput a = direct.processFrame(original, original.stamp);
    const core::VisionOutput& b = recorded.processFrame(played, played.stamp);
    ASSERT_EQ(a.state, b.state) << "frame " << k;
    EXPECT_EQ(a.matched, b.matched) << "frame " << k;
    // Depth is stored in 0.1 mm steps: the 3-D points move by ≤ 0.05 mm.
    EXPECT_NEAR(a.errorNorm, b.errorNorm, 2e-4) << "frame " << k;
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(a.twist[i], b.twist[i], 5e-3) << "frame " << k;
    servoing += b.state == core::VisionState::Servoing ? 1 : 0;
  }
  EXPECT_GT(servoing, kFrames / 2);  // the comparison is about a servo that ran
  EXPECT_FALSE(camera.grab(played));
  EXPECT_EQ(played.status, DeviceStatus::Disconnected);
  EXPECT_NE(camera.lastError().find("the end of the recorded frames (24)"), std::string::npos)
      << camera.lastError();
  EXPECT_EQ(camera.counters().frames, static_cast<std::uint64_t>(kFrames));
  EXPECT_EQ(camera.counters().dropped, 0u);
}

TEST(FolderCamera, DropsAndUnreadableFramesAreCountedAndNamed) {
  std::vector<RgbdFrame> frames = renderFrames();
  frames.resize(6);
  QTemporaryDir dir;
  const std::string folder = writeFolder(dir, frames);
  // The recording lost frames 2 and 3, and frame 4's colour file is not an image.
  std::string index = readText(folder + "/frames.csv");
  for (const char* lost : {"2,", "3,"}) {
    const auto at = index.find(std::string("\n") + lost);
    ASSERT_NE(at, std::string::npos);
    index.erase(at + 1, index.find('\n', at + 1) - at);
  }
  writeText(folder + "/frames.csv", index);
  writeText(folder + "/color_000004.png", "not a png");
  FolderCamera camera(folder, false);
  ASSERT_EQ(camera.frameCount(), 4u);
  RgbdFrame frame;
  ASSERT_TRUE(camera.grab(frame));
  ASSERT_TRUE(camera.grab(frame));
  EXPECT_EQ(camera.counters().dropped, 0u);
  EXPECT_FALSE(camera.grab(frame));  // 4: listed, unreadable
  EXPECT_EQ(frame.status, DeviceStatus::Fault);
  EXPECT_NE(camera.lastError().find("color_000004.png: cannot read the colour image"),
            std::string::npos)
      << camera.lastError();
  EXPECT_EQ(camera.counters().dropped, 2u);  // 2 and 3 never recorded
  EXPECT_EQ(camera.counters().corrupt, 1u);
  ASSERT_TRUE(camera.grab(frame)) << camera.lastError();  // and on with frame 5
  EXPECT_EQ(frame.sequence, 5u);
  EXPECT_EQ(frame.status, DeviceStatus::Ok);
}

TEST(FolderCamera, AMistakeInTheIndexIsNamedWithItsLine) {
  std::vector<RgbdFrame> frames = renderFrames();
  frames.resize(3);
  QTemporaryDir dir;
  const std::string folder = writeFolder(dir, frames);
  const std::string good = readText(folder + "/frames.csv");
  const auto expectError = [&](const std::string& index, const std::string& message) {
    writeText(folder + "/frames.csv", index);
    try {
      FolderCamera camera(folder, false);
      ADD_FAILURE() << "no error, expected: " << message;
    } catch (const std::runtime_error& error) {
      EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
    }
  };
  std::string swapped = good;
  swapped.replace(swapped.find("\n2,"), 3, "\n1,");
  expectError(swapped, "frames.csv:5: the sequence numbers must increase");
  std::string shortLine = good;
  shortLine.replace(shortLine.find(",depth_000001.png"), 17, "");
  expectError(shortLine, "frames.csv:4: a frame has 4 fields");
  expectError("sequence,stamp,color,depth\n", "frames.csv:1: 'sequence,stamp,color,depth' is not");
  std::filesystem::remove(folder + "/camera.cal");
  try {
    FolderCamera camera(folder, false);
    ADD_FAILURE() << "no error without camera.cal";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("camera.cal: cannot open the camera calibration"),
              std::string::npos)
        << error.what();
  }
}

TEST(UvcRgbdCamera, AnAbsentOrWrongDeviceIsNamedAndDisconnected) {
  QTemporaryDir dir;
  const std::string calibration = dir.filePath(QStringLiteral("d435.cal")).toStdString();
  writeText(calibration,
            "handover-studio rgbd-calibration 1\ncolor 640 480 615 615 320 240\n"
            "depth 640 480 385 385 320 240\ndepth_unit 0.001\n"
            "depth_to_color 1 0 0 0 1 0 0 0 1 0.015 0 0\n");
  UvcCameraOptions options;
  options.colorDevice = "/dev/handover-absent-video";
  options.depthDevice = "/dev/handover-absent-depth";
  options.calibration = calibration;
  UvcRgbdCamera absent(options);
  EXPECT_EQ(absent.open(),
            "camera /dev/handover-absent-video: cannot open (No such file or directory)");
  RgbdFrame frame;
  EXPECT_FALSE(absent.grab(frame));
  EXPECT_EQ(frame.status, DeviceStatus::Disconnected);

  options.colorDevice = "/dev/null";  // exists, but is no video device
  UvcRgbdCamera wrong(options);
  EXPECT_EQ(wrong.open(), "camera /dev/null: cannot open as a V4L2 video device");

  options.calibration = dir.filePath(QStringLiteral("none.cal")).toStdString();
  EXPECT_THROW(UvcRgbdCamera{options}, std::runtime_error);
}

}  // namespace
}  // namespace handover::drivers::camera
