// An oriented grasp rectangle in image pixels (u = column, right; v = row, down), the
// label form of the Cornell and Jacquard datasets and of the twin's own datasets.
#pragma once

#include <Eigen/Core>
#include <array>

#include "ggtwin/grasp.h"

namespace ggtwin::dataset {

struct GraspRectangle {
  double u_px = 0.0, v_px = 0.0;  // centre
  // Direction of the gripper opening, with ImageGrasp's convention: counter-clockwise as
  // seen in the image, axis (cos a, -sin a) in (u, v), wrapped to [-pi/2, pi/2).
  double angle_rad = 0.0;
  double opening_px = 0.0;  // side along the opening axis (the gripper's opening)
  double jaw_px = 0.0;      // side across it (the jaw's size)

  // Corners (u, v): c0->c1 runs along the opening axis, c1->c2 along the jaw.
  [[nodiscard]] std::array<Eigen::Vector2d, 4> corners() const;
  // The inverse of corners() for any four corners in that order (the reference's rule:
  // centre = mean, angle and opening from edge c0->c1, jaw from edge c1->c2).
  static GraspRectangle from_corners(const std::array<Eigen::Vector2d, 4>& corners_uv);
  // The image of this rectangle under an affine map of the image plane, (u, v, 1) -> (u', v').
  [[nodiscard]] GraspRectangle transformed(const Eigen::Matrix<double, 2, 3>& affine_uv) const;
  // An ImageGrasp at the rectangle's centre with its opening as width.
  [[nodiscard]] ImageGrasp as_image_grasp(double quality = 1.0) const;
  // The reference's predicted rectangle: opening = width, jaw = half of it.
  static GraspRectangle from_image_grasp(const ImageGrasp& grasp);
};

}  // namespace ggtwin::dataset
