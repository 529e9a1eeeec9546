// Between OpenCV's 8-bit BGR images and ViSP's RGBa images, and the calibration's pinhole
// intrinsics as ViSP's camera parameters (no distortion): shared by the camera ports.
#pragma once

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <opencv2/core.hpp>

#include "drivers/camera/rgbd_calibration.hpp"

namespace handover::drivers::camera {

// `bgr`: CV_8UC3 (or CV_8UC1 grey); `out` resized only when its size differs.
void bgrToRgba(const cv::Mat& bgr, vpImage<vpRGBa>& out);
void rgbaToBgr(const vpImage<vpRGBa>& rgba, cv::Mat& out);
vpCameraParameters intrinsicsOf(const PinholeIntrinsics& k);

}  // namespace handover::drivers::camera
