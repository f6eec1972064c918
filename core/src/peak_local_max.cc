#include "ggtwin/peak_local_max.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ggtwin {

std::vector<Peak> peak_local_max(const float* values, int rows, int cols, const PeakOptions& o) {
  std::vector<Peak> out;
  if (rows <= 0 || cols <= 0 || o.max_peaks <= 0) return out;
  const int d = std::max(o.min_distance, 0);
  const int border = o.exclude_border < 0 ? d : o.exclude_border;
  const cv::Mat q(rows, cols, CV_32F, const_cast<float*>(values));
  // Grey dilation = maximum filter; outside the image counts as -inf (never a maximum).
  cv::Mat local_max;
  cv::dilate(q, local_max,
             cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * d + 1, 2 * d + 1)),
             cv::Point(-1, -1), 1, cv::BORDER_CONSTANT,
             cv::Scalar(-std::numeric_limits<float>::infinity()));
  std::vector<Peak> candidates;
  for (int r = border; r < rows - border; ++r) {
    const float* qr = q.ptr<float>(r);
    const float* mr = local_max.ptr<float>(r);
    for (int c = border; c < cols - border; ++c) {
      if (qr[c] == mr[c] && qr[c] > o.threshold && std::isfinite(qr[c]))
        candidates.push_back({r, c, qr[c]});
    }
  }
  // Descending value; ties in raster order so results never depend on sort internals.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Peak& a, const Peak& b) { return a.value > b.value; });
  for (const Peak& p : candidates) {
    const bool too_close = std::any_of(out.begin(), out.end(), [&](const Peak& a) {
      return std::max(std::abs(a.row - p.row), std::abs(a.col - p.col)) <= d;
    });
    if (!too_close) out.push_back(p);
    if (static_cast<int>(out.size()) == o.max_peaks) break;
  }
  return out;
}

}  // namespace ggtwin
