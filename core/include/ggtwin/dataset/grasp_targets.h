// Training targets from positive rectangles (paper Sec. IV-B): over the centre third of
// each rectangle (a third of its opening, all of its jaw) Q = 1, cos 2phi, sin 2phi and
// width = min(opening, 150) / 150; later rectangles overwrite earlier ones. Elsewhere
// Q = 0, angle 0 (so cos 2phi = 1, as the reference) and width 0.
#pragma once

#include <vector>

#include "ggtwin/dataset/grasp_rectangle.h"

namespace ggtwin::dataset {

struct GraspTargets {
  int size = 0;
  std::vector<float> q, cos2phi, sin2phi, width;  // size^2 each, row-major
};

inline constexpr double kWidthScalePx = 150.0;  // the network's width head is width / 150

// Rectangles in the target image's pixels (u = column, v = row, pixel centres at integers).
// A pixel is covered when its centre lies inside (or on the edge of) the centre third.
GraspTargets make_grasp_targets(const std::vector<GraspRectangle>& positives, int size);

// Whether the pixel centre (u, v) lies in the rectangle (edges included).
bool rectangle_contains(const GraspRectangle& rect, double u_px, double v_px);

}  // namespace ggtwin::dataset
