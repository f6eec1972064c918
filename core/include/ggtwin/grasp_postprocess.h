// From GG-CNN's raw heads to a grasp map and ranked image grasps (paper Sec. IV-C/V-D):
// angle = atan2(sin 2phi, cos 2phi) / 2, width = 150 * raw width, Gaussian filtering of
// Q, angle and width (sigma in network pixels, 0 = off), then local maxima of Q.
#pragma once

#include <vector>

#include "ggtwin/grasp.h"
#include "ggtwin/grasp_map.h"
#include "ggtwin/peak_local_max.h"

namespace ggtwin {

struct RawGraspMaps {
  int size = 0;
  std::vector<float> q, cos2phi, sin2phi, width;  // size^2 each, unfiltered
};

struct PostprocessOptions {
  double q_sigma_px = 2.0;  // the reference's values
  double angle_sigma_px = 2.0;
  double width_sigma_px = 1.0;
  double width_scale_px = 150.0;
  PeakOptions peaks;
};

GraspMap postprocess(const RawGraspMaps& raw, const PostprocessOptions& options);
// Ranked image grasps in the map's own pixel coordinates: first the global maximum of
// Q, then the other local maxima (peak_local_max), at most options.max_peaks in all.
std::vector<ImageGrasp> grasps_from_map(const GraspMap& map, const PeakOptions& options);

}  // namespace ggtwin
