// Image and intrinsics conversions of the camera ports (image_conversion.hpp).
#include "drivers/camera/image_conversion.hpp"

namespace handover::drivers::camera {

void bgrToRgba(const cv::Mat& bgr, vpImage<vpRGBa>& out) {
  const auto width = static_cast<unsigned>(bgr.cols), height = static_cast<unsigned>(bgr.rows);
  if (out.getWidth() != width || out.getHeight() != height) out.resize(height, width);
  const bool grey = bgr.channels() == 1;
  for (unsigned v = 0; v < height; ++v) {
    const unsigned char* row = bgr.ptr<unsigned char>(static_cast<int>(v));
    vpRGBa* target = out[v];
    for (unsigned u = 0; u < width; ++u) {
      if (grey) {
        target[u] = vpRGBa(row[u], row[u], row[u], 255);
      } else {
        target[u] = vpRGBa(row[3 * u + 2], row[3 * u + 1], row[3 * u], 255);
      }
    }
  }
}

void rgbaToBgr(const vpImage<vpRGBa>& rgba, cv::Mat& out) {
  const int width = static_cast<int>(rgba.getWidth()), height = static_cast<int>(rgba.getHeight());
  out.create(height, width, CV_8UC3);
  for (int v = 0; v < height; ++v) {
    unsigned char* row = out.ptr<unsigned char>(v);
    const vpRGBa* source = rgba[static_cast<unsigned>(v)];
    for (int u = 0; u < width; ++u) {
      row[3 * u] = source[u].B;
      row[3 * u + 1] = source[u].G;
      row[3 * u + 2] = source[u].R;
    }
  }
}

vpCameraParameters intrinsicsOf(const PinholeIntrinsics& k) {
  return vpCameraParameters(k.fx, k.fy, k.cx, k.cy);
}

}  // namespace handover::drivers::camera
