// Local maxima of a grasp-quality map with the semantics of skimage.feature.
// peak_local_max (as the GG-CNN reference uses it): a peak equals the maximum of its
// (2*min_distance+1)^2 neighbourhood, exceeds the threshold, lies at least
// `exclude_border` pixels from the edge; peaks are taken in descending value and any
// peak within Chebyshev distance min_distance of a stronger accepted one is dropped.
#pragma once

#include <vector>

namespace ggtwin {

struct Peak {
  int row = 0, col = 0;
  float value = 0.0f;
};

struct PeakOptions {
  int min_distance = 10;    // px
  float threshold = 0.1f;   // absolute: value must be strictly greater
  int exclude_border = -1;  // px; -1 = min_distance (skimage's exclude_border=True)
  int max_peaks = 3;
  // grasps_from_map only: each grasp moves to the centre of its plateau of Q at or above
  // this fraction of its own value (quality_plateau.h), and peaks on the plateau of a
  // stronger one are dropped; 0 = off, the reference's argmax and peaks.
  float plateau_fraction = 0.0f;
};

std::vector<Peak> peak_local_max(const float* values, int rows, int cols,
                                 const PeakOptions& options);

}  // namespace ggtwin
