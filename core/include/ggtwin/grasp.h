// Grasps in the paper's two spaces (Morrison et al. 2018, Sec. III).
#pragma once

#include <Eigen/Core>

namespace ggtwin {

// g~ = (s, phi~, w~, q): a grasp in image space. The angle is measured counter-clockwise
// as seen in the image (u right, v down), i.e. the grasp axis points along
// (cos phi, -sin phi) in (u, v); it is defined modulo pi and kept in [-pi/2, pi/2).
struct ImageGrasp {
  double u_px = 0.0;  // column
  double v_px = 0.0;  // row
  double angle_rad = 0.0;
  double width_px = 0.0;  // gripper opening in image pixels
  double quality = 0.0;   // in [0, 1]
};

// g = (p, phi, w, q): a grasp in the robot base frame. The gripper closes along the
// horizontal axis (cos phi, sin phi, 0) of the base frame, centred at position_m.
struct WorldGrasp {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double angle_rad = 0.0;  // rotation about base z, in [-pi/2, pi/2)
  double width_m = 0.0;
  double quality = 0.0;
};

// Wraps an angle into [-pi/2, pi/2): parallel-jaw grasps are symmetric under pi.
double wrap_grasp_angle(double angle_rad);

}  // namespace ggtwin
