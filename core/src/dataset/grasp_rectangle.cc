#include "ggtwin/dataset/grasp_rectangle.h"

#include <cmath>

namespace ggtwin::dataset {

std::array<Eigen::Vector2d, 4> GraspRectangle::corners() const {
  const Eigen::Vector2d along(std::cos(angle_rad), -std::sin(angle_rad));  // opening axis
  const Eigen::Vector2d across(-along.y(), along.x());
  const Eigen::Vector2d c(u_px, v_px);
  const Eigen::Vector2d a = along * (opening_px / 2.0), b = across * (jaw_px / 2.0);
  return {c - a - b, c + a - b, c + a + b, c - a + b};
}

GraspRectangle GraspRectangle::from_corners(const std::array<Eigen::Vector2d, 4>& p) {
  GraspRectangle r;
  const Eigen::Vector2d centre = (p[0] + p[1] + p[2] + p[3]) / 4.0;
  r.u_px = centre.x();
  r.v_px = centre.y();
  const Eigen::Vector2d e0 = p[1] - p[0], e1 = p[2] - p[1];
  r.angle_rad = wrap_grasp_angle(std::atan2(-e0.y(), e0.x()));
  r.opening_px = e0.norm();
  r.jaw_px = e1.norm();
  return r;
}

GraspRectangle GraspRectangle::transformed(const Eigen::Matrix<double, 2, 3>& affine_uv) const {
  std::array<Eigen::Vector2d, 4> p = corners();
  for (Eigen::Vector2d& q : p) q = affine_uv.leftCols<2>() * q + affine_uv.col(2);
  return from_corners(p);
}

ImageGrasp GraspRectangle::as_image_grasp(double quality) const {
  ImageGrasp g;
  g.u_px = u_px;
  g.v_px = v_px;
  g.angle_rad = angle_rad;
  g.width_px = opening_px;
  g.quality = quality;
  return g;
}

GraspRectangle GraspRectangle::from_image_grasp(const ImageGrasp& grasp) {
  GraspRectangle r;
  r.u_px = grasp.u_px;
  r.v_px = grasp.v_px;
  r.angle_rad = wrap_grasp_angle(grasp.angle_rad);
  r.opening_px = grasp.width_px;
  r.jaw_px = grasp.width_px / 2.0;
  return r;
}

}  // namespace ggtwin::dataset
