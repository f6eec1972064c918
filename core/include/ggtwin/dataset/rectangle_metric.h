// The rectangle metric (Jiang et al. 2011, as GG-CNN evaluates, paper Sec. IV-D): a
// predicted grasp is correct when its angle is within 30 degrees of a ground-truth
// rectangle's (modulo pi) and their intersection over union exceeds 0.25. The predicted
// rectangle is the grasp's width as opening and half of that as jaw.
#pragma once

#include <numbers>
#include <vector>

#include "ggtwin/dataset/grasp_rectangle.h"
#include "ggtwin/grasp.h"

namespace ggtwin::dataset {

struct RectangleMetricOptions {
  double min_iou = 0.25;                          // IoU must exceed this
  double max_angle_rad = std::numbers::pi / 6.0;  // |angle difference| must not exceed this
};

// Exact area of the intersection over the union of two rotated rectangles (convex
// polygon clipping); 0 when either is degenerate.
double rectangle_iou(const GraspRectangle& a, const GraspRectangle& b);
// |a - b| modulo pi, in [0, pi/2].
double grasp_angle_difference(double a_rad, double b_rad);

// Whether `predicted` matches any rectangle of `truth`.
bool rectangle_matches(const GraspRectangle& predicted, const std::vector<GraspRectangle>& truth,
                       const RectangleMetricOptions& options = {});

// Index of the first of the first k ranked grasps that matches, or -1 (top-k correct
// when >= 0). Grasps and truth in the same pixel frame.
int first_match_in_top_k(const std::vector<ImageGrasp>& ranked,
                         const std::vector<GraspRectangle>& truth, int k,
                         const RectangleMetricOptions& options = {});

}  // namespace ggtwin::dataset
