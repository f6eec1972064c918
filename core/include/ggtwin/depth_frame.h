// One frame of a depth camera: the image, what it was taken with and from where.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "ggtwin/camera_intrinsics.h"
#include "ggtwin/depth_image.h"

namespace ggtwin {

struct DepthFrame {
  DepthImage image;
  CameraIntrinsics intrinsics;
  double stamp_s = 0.0;  // on the run's clock: when the image was seen
  std::uint64_t sequence = 0;
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
};

}  // namespace ggtwin
