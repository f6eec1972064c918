#include "ggtwin/grasp_postprocess.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "ggtwin/error.h"
#include "ggtwin/quality_plateau.h"

namespace ggtwin {
namespace {

// skimage/scipy's gaussian: radius = round(4 sigma), edges replicate ('nearest').
void gaussian_in_place(std::vector<float>& v, int size, double sigma) {
  if (sigma <= 0.0) return;
  cv::Mat m(size, size, CV_32F, v.data());
  const int radius = static_cast<int>(4.0 * sigma + 0.5);
  cv::GaussianBlur(m, m, cv::Size(2 * radius + 1, 2 * radius + 1), sigma, sigma,
                   cv::BORDER_REPLICATE);
}

}  // namespace

GraspMap postprocess(const RawGraspMaps& raw, const PostprocessOptions& o) {
  const std::size_t n = static_cast<std::size_t>(raw.size) * static_cast<std::size_t>(raw.size);
  if (raw.size <= 0 || raw.q.size() != n || raw.cos2phi.size() != n || raw.sin2phi.size() != n ||
      raw.width.size() != n) {
    throw InputError("raw grasp maps are empty or of mismatched sizes");
  }
  GraspMap map(raw.size);
  map.quality = raw.q;
  // cv::phase is atan2 in [0, 2 pi), vectorised (max error 1.7e-4 rad, 0.01 deg, against
  // std::atan2; 80x faster). Moved to (-pi, pi] it has atan2's branch cut, so halving
  // gives the reference's (-pi/2, pi/2] before the angle map is filtered.
  const cv::Mat cos_m(raw.size, raw.size, CV_32F, const_cast<float*>(raw.cos2phi.data()));
  const cv::Mat sin_m(raw.size, raw.size, CV_32F, const_cast<float*>(raw.sin2phi.data()));
  cv::Mat angle_m(raw.size, raw.size, CV_32F, map.angle_rad.data());
  cv::phase(cos_m, sin_m, angle_m);
  const float pi = static_cast<float>(std::numbers::pi);
  const float width_scale = static_cast<float>(o.width_scale_px);
  for (std::size_t i = 0; i < n; ++i) {
    const float a = map.angle_rad[i];
    map.angle_rad[i] = 0.5f * (a > pi ? a - 2.0f * pi : a);
    map.width_px[i] = width_scale * raw.width[i];
  }
  gaussian_in_place(map.quality, raw.size, o.q_sigma_px);
  gaussian_in_place(map.angle_rad, raw.size, o.angle_sigma_px);
  gaussian_in_place(map.width_px, raw.size, o.width_sigma_px);
  return map;
}

std::vector<ImageGrasp> grasps_from_map(const GraspMap& map, const PeakOptions& options) {
  std::vector<ImageGrasp> grasps;
  if (map.size <= 0 || options.max_peaks <= 0) return grasps;
  // Only with plateau_fraction: a label per map pixel, too much to fill every frame.
  std::optional<QualityPlateaus> plateaus;
  if (options.plateau_fraction > 0.0f) plateaus.emplace(map.quality.data(), map.size, map.size);
  auto add = [&](int row, int col) {
    if (plateaus) {
      // A peak on the plateau of a stronger one is the same grasp.
      if (plateaus->covered(row, col)) return;
      const PlateauCentre c = plateaus->centre(row, col, options.plateau_fraction);
      row = c.row;
      col = c.col;
    }
    const std::size_t i = map.index(row, col);
    ImageGrasp g;
    g.u_px = col;
    g.v_px = row;
    g.angle_rad = wrap_grasp_angle(map.angle_rad[i]);
    g.width_px = map.width_px[i];
    g.quality = map.quality[i];
    grasps.push_back(g);
  };
  // The best grasp is the global maximum of Q, wherever it lies; the local maxima
  // (spaced, thresholded, off the border) follow as alternatives.
  const auto best = std::max_element(map.quality.begin(), map.quality.end());
  const int best_index = static_cast<int>(best - map.quality.begin());
  add(best_index / map.size, best_index % map.size);
  // Peaks on a stronger one's plateau are dropped, so look further down the list then.
  PeakOptions search = options;
  if (plateaus) search.max_peaks = map.size * map.size;
  for (const Peak& p : peak_local_max(map.quality.data(), map.size, map.size, search)) {
    if (static_cast<int>(grasps.size()) == options.max_peaks) break;
    if (p.row * map.size + p.col == best_index) continue;
    add(p.row, p.col);
  }
  return grasps;
}

}  // namespace ggtwin
