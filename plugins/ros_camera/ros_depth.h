// sensor_msgs/Image depth and sensor_msgs/CameraInfo to ggtwin's types.
#pragma once

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include "ggtwin/camera_intrinsics.h"
#include "ggtwin/depth_image.h"

namespace ggtwin::ros_bridge {

// 16UC1 (units of `unit_m`, realsense2_camera's millimetres by default) or 32FC1
// (metres); 0 and NaN become NaN. Throws InputError for other encodings or bad sizes.
DepthImage depth_from_image(const sensor_msgs::Image& msg, double unit_m);

// K = [fx 0 cx; 0 fy cy; 0 0 1], D = k1 k2 p1 p2 k3 (plumb_bob).
CameraIntrinsics intrinsics_from_info(const sensor_msgs::CameraInfo& info);

}  // namespace ggtwin::ros_bridge
