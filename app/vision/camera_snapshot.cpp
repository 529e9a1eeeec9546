// Filling a CameraSnapshot: the image converted to 0xAARRGGBB, the features projected with the
// camera's intrinsics.
#include "app/vision/camera_snapshot.hpp"

#include <algorithm>

namespace handover::app {
namespace {

template <typename Points, typename Project>
int copyPoints(const Points& points, std::array<ImagePoint, CameraSnapshot::kMaxPoints>& out,
               Project project) {
  int count = 0;
  for (const auto& point : points) {
    if (count == CameraSnapshot::kMaxPoints) break;
    ImagePoint p;
    if (!project(point, p)) continue;
    out[static_cast<std::size_t>(count++)] = p;
  }
  return count;
}

}  // namespace

void fillCameraSnapshot(const vpImage<vpRGBa>& color, const vpCameraParameters& intrinsics,
                        const core::VisionPipeline& pipeline, double stamp, CameraSnapshot& out) {
  out.stamp = stamp;
  out.width = std::min<int>(static_cast<int>(color.getWidth()), CameraSnapshot::kMaxWidth);
  out.height = std::min<int>(static_cast<int>(color.getHeight()), CameraSnapshot::kMaxHeight);
  for (int row = 0; row < out.height; ++row) {
    const vpRGBa* source = color[static_cast<unsigned int>(row)];
    std::uint32_t* target = out.pixels.data() + static_cast<std::size_t>(row) * out.width;
    for (int column = 0; column < out.width; ++column) {
      const vpRGBa& c = source[column];
      target[column] =
          0xFF000000u | (std::uint32_t{c.R} << 16) | (std::uint32_t{c.G} << 8) | std::uint32_t{c.B};
    }
  }
  const core::VisionOutput& output = pipeline.output();
  out.state = output.state;
  out.errorNorm = output.errorNorm;
  out.trajectoryPhase = output.trajectoryPhase;
  const bool servoing = output.state == core::VisionState::Servoing;
  const auto pixel = [](const Eigen::Vector2d& p, ImagePoint& q) {
    q = {static_cast<float>(p.x()), static_cast<float>(p.y())};
    return true;
  };
  // u = u0 + px·X/Z, v = v0 + py·Y/Z (the pinhole model of the intrinsics, no distortion).
  const auto projected = [&intrinsics](const Eigen::Vector3d& p, ImagePoint& q) {
    if (!(p.z() > 1e-6)) return false;
    q = {static_cast<float>(intrinsics.get_u0() + intrinsics.get_px() * p.x() / p.z()),
         static_cast<float>(intrinsics.get_v0() + intrinsics.get_py() * p.y() / p.z())};
    return true;
  };
  out.trackedCount = servoing ? copyPoints(pipeline.tracker().pixels(), out.tracked, pixel) : 0;
  out.desiredCount = servoing ? copyPoints(pipeline.desiredPoints(), out.desired, projected) : 0;
  int removed = 0;
  for (const core::Correspondence& c : pipeline.rejected()) {
    if (removed == CameraSnapshot::kMaxPoints) break;
    pixel(c.currentPixel, out.removed[static_cast<std::size_t>(removed++)]);
  }
  out.removedCount = removed;
}

}  // namespace handover::app
