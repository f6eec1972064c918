// The paper's Eq. (1): g = t_RC(t_CI(g~)). t_CI takes an image grasp to the camera
// frame using its depth and the intrinsics; t_RC takes it to the robot base frame.
// Both have inverses, so a grasp round-trips base -> image -> base.
#pragma once

#include <Eigen/Geometry>

#include "ggtwin/camera_intrinsics.h"
#include "ggtwin/grasp.h"

namespace ggtwin {

// A grasp in the camera frame (x right, y down, z along the optical axis): centre,
// closing axis (unit vector) and opening.
struct CameraGrasp {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double width_m = 0.0;
  double quality = 0.0;
};

// t_CI: depth_m is the depth (along the optical axis) at the grasp centre. The opening
// converts at that depth: w_m = w_px * z / fx (the axis lies in the image plane).
CameraGrasp image_to_camera(const ImageGrasp& g, double depth_m, const CameraIntrinsics& K);
// t_CI^-1: projects the centre and the opening back into the image.
ImageGrasp camera_to_image(const CameraGrasp& g, const CameraIntrinsics& K);

// t_RC: the closing axis is projected onto the base's horizontal plane to give phi.
WorldGrasp camera_to_world(const CameraGrasp& g, const Eigen::Isometry3d& T_base_camera);
// t_RC^-1: the axis is the direction in the camera's image plane whose horizontal
// projection in the base frame has angle phi (exact unless the camera looks horizontally).
CameraGrasp world_to_camera(const WorldGrasp& g, const Eigen::Isometry3d& T_base_camera);

// Eq. (1) composed.
WorldGrasp image_to_world(const ImageGrasp& g, double depth_m, const CameraIntrinsics& K,
                          const Eigen::Isometry3d& T_base_camera);
ImageGrasp world_to_image(const WorldGrasp& g, const CameraIntrinsics& K,
                          const Eigen::Isometry3d& T_base_camera);

}  // namespace ggtwin
