#include "ggtwin/grasp_transforms.h"

#include <cmath>
#include <numbers>

namespace ggtwin {

double wrap_grasp_angle(double angle_rad) {
  const double pi = std::numbers::pi;
  double a = std::fmod(angle_rad + pi / 2.0, pi);
  if (a < 0.0) a += pi;
  return a - pi / 2.0;
}

CameraGrasp image_to_camera(const ImageGrasp& g, double depth_m, const CameraIntrinsics& K) {
  CameraGrasp c;
  c.position_m = K.deproject(g.u_px, g.v_px, depth_m);
  // Image angle is counter-clockwise with v down, so the axis is (cos, -sin) in (u, v),
  // which is the camera frame's (x, y) direction.
  c.axis = Eigen::Vector3d(std::cos(g.angle_rad), -std::sin(g.angle_rad), 0.0);
  c.width_m = g.width_px * depth_m / K.fx;
  c.quality = g.quality;
  return c;
}

ImageGrasp camera_to_image(const CameraGrasp& c, const CameraIntrinsics& K) {
  ImageGrasp g;
  const Eigen::Vector2d uv = K.project(c.position_m);
  g.u_px = uv.x();
  g.v_px = uv.y();
  // The axis component along the optical axis does not show in the image.
  g.angle_rad = wrap_grasp_angle(std::atan2(-c.axis.y(), c.axis.x()));
  g.width_px = c.width_m * K.fx / c.position_m.z();
  g.quality = c.quality;
  return g;
}

WorldGrasp camera_to_world(const CameraGrasp& c, const Eigen::Isometry3d& T_base_camera) {
  WorldGrasp w;
  w.position_m = T_base_camera * c.position_m;
  const Eigen::Vector3d axis_base = T_base_camera.linear() * c.axis;
  w.angle_rad = wrap_grasp_angle(std::atan2(axis_base.y(), axis_base.x()));
  w.width_m = c.width_m;
  w.quality = c.quality;
  return w;
}

CameraGrasp world_to_camera(const WorldGrasp& w, const Eigen::Isometry3d& T_base_camera) {
  CameraGrasp c;
  c.position_m = T_base_camera.inverse() * w.position_m;
  // Find a*x_c + b*y_c (camera image-plane axes, in the base frame) whose horizontal
  // projection is parallel to d = (cos phi, sin phi): cross2(a*X + b*Y, d) = 0.
  const Eigen::Matrix3d R = T_base_camera.linear();
  const Eigen::Vector2d d(std::cos(w.angle_rad), std::sin(w.angle_rad));
  const Eigen::Vector2d X = R.col(0).head<2>();
  const Eigen::Vector2d Y = R.col(1).head<2>();
  auto cross2 = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return p.x() * q.y() - p.y() * q.x();
  };
  double a = cross2(Y, d);
  double b = -cross2(X, d);
  const double n = std::hypot(a, b);
  if (n < 1e-12) {
    a = 1.0;  // camera looks horizontally along d: any image axis is as good
    b = 0.0;
  } else {
    a /= n;
    b /= n;
  }
  c.axis = Eigen::Vector3d(a, b, 0.0);
  c.width_m = w.width_m;
  c.quality = w.quality;
  return c;
}

WorldGrasp image_to_world(const ImageGrasp& g, double depth_m, const CameraIntrinsics& K,
                          const Eigen::Isometry3d& T_base_camera) {
  return camera_to_world(image_to_camera(g, depth_m, K), T_base_camera);
}

ImageGrasp world_to_image(const WorldGrasp& w, const CameraIntrinsics& K,
                          const Eigen::Isometry3d& T_base_camera) {
  return camera_to_image(world_to_camera(w, T_base_camera), K);
}

}  // namespace ggtwin
