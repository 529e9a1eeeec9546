// The simulated camera's renderer (drivers/sim_camera): its ray-cast colour against ViSP's
// vpImageSimulator on the same poses (the same pixels drawn up to the outlines, the same colours
// inside the faces),
// the depth against the plane of the ground-truth face at each pixel, and the frame's noise: the
// documented σ per channel and in depth, fresh in every frame and row.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

#include "drivers/sim_camera/sim_objects.hpp"
#include "drivers/sim_camera/sim_rgbd_camera.hpp"
#include "vision_scene.hpp"

namespace handover {
namespace {

drivers::SimCameraConfig vga() {
  drivers::SimCameraConfig c;
  c.width = 640;
  c.height = 480;
  return c;
}

int channelDifference(const vpRGBa& a, const vpRGBa& b) {
  return std::max({std::abs(a.R - b.R), std::abs(a.G - b.G), std::abs(a.B - b.B)});
}

bool isBackground(const vpRGBa& c, const vpRGBa& background) {
  return c.R == background.R && c.G == background.G && c.B == background.B;
}

TEST(CameraRender, TheColourIsVpImageSimulatorsUpToTheEdges) {
  const drivers::SimObject obj = drivers::simObject("box_textured");
  drivers::SimRgbdCamera camera(obj.object, vga());
  const vpRGBa background = camera.config().background;
  const vpColVector y(std::vector<double>{0, 1, 0});
  const vpColVector x(std::vector<double>{1, 0, 0});
  for (const vpHomogeneousMatrix& cMo :
       {obj.graspPose, test::orbitPose(0.35, 12.0, y), test::orbitPose(0.3, 35.0, y, 20.0),
        test::orbitPose(0.4, -25.0, x, -10.0)}) {
    drivers::RgbdFrame frame;
    camera.render(cMo, frame, false);
    vpImage<vpRGBa> reference;
    camera.renderReference(cMo, reference);
    int drawnBoth = 0, drawnOne = 0, close = 0, interior = 0;
    double sumDifference = 0.0;
    for (unsigned int i = 1; i + 1 < frame.color.getHeight(); ++i) {
      for (unsigned int j = 1; j + 1 < frame.color.getWidth(); ++j) {
        const bool mine = !isBackground(frame.color[i][j], background);
        const bool theirs = !isBackground(reference[i][j], background);
        if (mine != theirs) {
          ++drawnOne;
          continue;
        }
        if (!mine) continue;
        ++drawnBoth;
        // Away from the outline: the four neighbours drawn by both (the seams between two faces
        // stay in, a few hundred pixels).
        bool inside = true;
        for (const auto& [di, dj] :
             {std::pair{-1, 0}, std::pair{1, 0}, std::pair{0, -1}, std::pair{0, 1}}) {
          const unsigned int ni = i + di, nj = j + dj;
          inside = inside && !isBackground(frame.color[ni][nj], background) &&
                   !isBackground(reference[ni][nj], background);
        }
        if (!inside) continue;
        ++interior;
        const int d = channelDifference(frame.color[i][j], reference[i][j]);
        sumDifference += d;
        if (d == 0) ++close;
      }
    }
    std::printf("drawn by both %d, by one %d; interior %d: %.2f %% identical, mean %.3f\n",
                drawnBoth, drawnOne, interior, 100.0 * close / std::max(interior, 1),
                sumDifference / std::max(interior, 1));
    ASSERT_GT(drawnBoth, 10000);
    // Coverage: only pixels along the faces' outlines may differ.
    EXPECT_LT(drawnOne, drawnBoth / 50);
    // Inside the faces the colours are vpImageSimulator's own (the same texel mapping and
    // bilinear weights; a rounding apart at most where a weight meets a half).
    EXPECT_GT(close, interior * 99 / 100) << close << " of " << interior;
    EXPECT_LT(sumDifference / interior, 0.05);
  }
}

// Every pixel, on a close and a far pose: a pixel the ground truth (faceMap = faceAt at every
// pixel: every face's ray test) puts on a face has that face's depth and is drawn, any other is
// background — the renderer's per-row spans leave out no pixel a face covers.
TEST(CameraRender, DepthIsTheZOfTheFaceSeenAtEachPixel) {
  const drivers::SimObject obj = drivers::simObject("box_textured");
  drivers::SimRgbdCamera camera(obj.object, vga());
  const vpCameraParameters& K = camera.intrinsics();
  for (const vpHomogeneousMatrix& cMo :
       {test::orbitPose(0.3, 30.0, vpColVector(std::vector<double>{0, 1, 0})), obj.graspPose,
        test::orbitPose(0.4, -25.0, vpColVector(std::vector<double>{1, 0, 0}), -10.0)}) {
    drivers::RgbdFrame frame;
    camera.render(cMo, frame, false);
    // Z where the pixel's ray d = ((j − u0)/px, (i − v0)/py, 1) meets the face's plane: with the
    // plane through corner c0 with normal n (camera frame), z = n·c0 / n·d.
    const auto planeZ = [&](int face, unsigned int i, unsigned int j) {
      const drivers::TexturedFace& f = obj.object.faces[static_cast<std::size_t>(face)];
      Eigen::Vector3d corners[3];
      for (int c = 0; c < 3; ++c) {
        const int at = c == 2 ? 3 : c;
        vpColVector X(4);
        for (unsigned int a = 0; a < 3; ++a) X[a] = f.corners[static_cast<std::size_t>(at)][a];
        X[3] = 1.0;
        const vpColVector Y = cMo * X;
        corners[c] = Eigen::Vector3d(Y[0], Y[1], Y[2]);
      }
      const Eigen::Vector3d n = (corners[1] - corners[0]).cross(corners[2] - corners[0]);
      const Eigen::Vector3d d((j - K.get_u0()) / K.get_px(), (i - K.get_v0()) / K.get_py(), 1.0);
      return n.dot(corners[0]) / n.dot(d);
    };
    int checked = 0, wrong = 0;
    const std::vector<int> faces = camera.faceMap(cMo);
    for (unsigned int i = 0; i < frame.depth.getHeight(); ++i) {
      for (unsigned int j = 0; j < frame.depth.getWidth(); ++j) {
        const int face = faces[std::size_t{i} * frame.depth.getWidth() + j];
        if (i % 61 == 0 && j % 67 == 0) {
          EXPECT_EQ(face, camera.faceAt(cMo, j, i));  // the map is faceAt
        }
        const float z = frame.depth[i][j];
        const bool drawn = !isBackground(frame.color[i][j], camera.config().background);
        const bool right =
            face < 0 ? z == 0.0f && !drawn : drawn && std::abs(z - planeZ(face, i, j)) < 1e-6;
        if (!right && ++wrong <= 5)
          ADD_FAILURE() << "pixel " << i << "," << j << ": face " << face << ", z " << z;
        checked += face >= 0 ? 1 : 0;
      }
    }
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(checked, 20000);
  }
}

TEST(CameraRender, TheNoiseHasItsSigmaOnEveryPixel) {
  const drivers::SimObject obj = drivers::simObject("box_textured");
  drivers::SimCameraConfig config = vga();
  config.colorNoise = 4.0;
  drivers::SimRgbdCamera camera(obj.object, config);
  drivers::RgbdFrame clean, noisy;
  camera.render(obj.graspPose, clean, false);
  camera.render(obj.graspPose, noisy, true);
  double sum = 0.0, squares = 0.0;
  double depthSquares = 0.0;
  int n = 0, depthSamples = 0;
  for (unsigned int i = 0; i < clean.color.getHeight(); ++i) {
    for (unsigned int j = 0; j < clean.color.getWidth(); ++j) {
      const int c = clean.color[i][j].G;
      if (c < 20 || c > 235) continue;  // away from the clamp at 0 and 255
      const double d = noisy.color[i][j].G - c;
      sum += d;
      squares += d * d;
      ++n;
      if (clean.depth[i][j] > 0.0f) {
        const double dz = noisy.depth[i][j] - clean.depth[i][j];
        depthSquares += dz * dz;
        ++depthSamples;
      }
    }
  }
  ASSERT_GT(n, 100000);
  const double mean = sum / n;
  const double sigma = std::sqrt(squares / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.05);
  // Rounding to grey levels adds 1/12 of a level² to σ² = 16.
  EXPECT_NEAR(sigma, std::sqrt(16.0 + 1.0 / 12.0), 0.1);
  ASSERT_GT(depthSamples, 10000);
  EXPECT_NEAR(std::sqrt(depthSquares / depthSamples), config.depthNoise, 0.05 * config.depthNoise);
}

// The noise of two frames of the same view, and of neighbouring rows of one frame, is
// uncorrelated (each row of each frame draws its own place in the noise tables).
TEST(CameraRender, TheNoiseIsFreshInEveryFrameAndRow) {
  const drivers::SimObject obj = drivers::simObject("box_textured");
  drivers::SimCameraConfig config = vga();
  config.colorNoise = 4.0;
  drivers::SimRgbdCamera camera(obj.object, config);
  drivers::RgbdFrame clean, first, second;
  camera.render(obj.graspPose, clean, false);
  camera.render(obj.graspPose, first, true);
  camera.render(obj.graspPose, second, true);
  const auto noise = [&](const drivers::RgbdFrame& f, unsigned int i, unsigned int j) {
    return static_cast<double>(f.color[i][j].G) - clean.color[i][j].G;
  };
  double frames = 0.0, rows = 0.0, squares = 0.0;
  double depthFrames = 0.0, depthSquares = 0.0;
  int n = 0;
  for (unsigned int i = 0; i + 1 < clean.color.getHeight(); ++i) {
    for (unsigned int j = 0; j < clean.color.getWidth(); ++j) {
      const int c = clean.color[i][j].G, below = clean.color[i + 1][j].G;
      if (c < 20 || c > 235 || below < 20 || below > 235) continue;  // away from the clamps
      const double a = noise(first, i, j);
      frames += a * noise(second, i, j);
      rows += a * noise(first, i + 1, j);
      squares += a * a;
      ++n;
      if (clean.depth[i][j] > 0.0f) {
        const double za = first.depth[i][j] - clean.depth[i][j];
        depthFrames += za * (second.depth[i][j] - clean.depth[i][j]);
        depthSquares += za * za;
      }
    }
  }
  ASSERT_GT(n, 100000);
  // Correlation coefficients; 1/√n ≈ 0.003 is the sampling scale.
  EXPECT_LT(std::abs(frames / squares), 0.02);
  EXPECT_LT(std::abs(rows / squares), 0.02);
  EXPECT_LT(std::abs(depthFrames / depthSquares), 0.02);
  // The alpha channel stays opaque.
  for (unsigned int i = 0; i < first.color.getHeight(); i += 17) {
    for (unsigned int j = 0; j < first.color.getWidth(); j += 13)
      EXPECT_EQ(first.color[i][j].A, 255);
  }
}

}  // namespace
}  // namespace handover
