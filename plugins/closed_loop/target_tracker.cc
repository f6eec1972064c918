#include "target_tracker.h"

#include <cmath>
#include <limits>

namespace closed_loop {

void TargetTracker::reset() {
  last_px_.reset();
  history_.clear();
}

std::optional<TrackedGrasp> TargetTracker::update(const ggtwin::Detection& detection,
                                                  const ggtwin::DepthFrame* frame) {
  const int n = std::min<int>(candidates_, static_cast<int>(detection.world_grasps.size()));
  auto seen = [&](int i) {
    if (frame == nullptr) return true;
    const auto& g = detection.image_grasps[static_cast<std::size_t>(i)];
    const int u = static_cast<int>(g.u_px), v = static_cast<int>(g.v_px);
    const ggtwin::DepthImage& img = frame->image;
    return u >= 0 && v >= 0 && u < img.width && v < img.height &&
           ggtwin::DepthImage::valid(img.at(v, u));
  };
  // A candidate the detector flagged (too wide, a finger landing on something, the bare
  // table) is followed only while none of the others fits: the nearest-to-last rule
  // would otherwise hop from a grasp that fits to a flagged neighbour.
  auto flagged = [&](int i) {
    if (detection.checks.size() != detection.world_grasps.size()) return false;
    const ggtwin::GraspVerdict v = detection.checks[static_cast<std::size_t>(i)].verdict;
    return v != ggtwin::GraspVerdict::fits && v != ggtwin::GraspVerdict::unchecked;
  };
  auto usable = [&](int i) {
    return detection.world_grasps[static_cast<std::size_t>(i)].quality >= min_quality_ && seen(i);
  };
  bool any_fits = false;
  for (int i = 0; i < n; ++i) any_fits = any_fits || (usable(i) && !flagged(i));
  auto good = [&](int i) { return usable(i) && !(any_fits && flagged(i)); };
  int best = -1;  // the best-ranked good grasp: the global maximum on the first frame
  for (int i = 0; i < n && best < 0; ++i)
    if (good(i)) best = i;
  if (best < 0) return std::nullopt;
  if (last_px_) {
    double best_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      if (!good(i)) continue;
      const auto& g = detection.image_grasps[static_cast<std::size_t>(i)];
      const double d = (Eigen::Vector2d(g.u_px, g.v_px) - *last_px_).norm();
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
  }
  const auto& wg = detection.world_grasps[static_cast<std::size_t>(best)];
  const auto& ig = detection.image_grasps[static_cast<std::size_t>(best)];
  last_px_ = Eigen::Vector2d(ig.u_px, ig.v_px);
  TrackedGrasp pick;
  pick.surface_m = wg.position_m;
  pick.angle_rad = wg.angle_rad;
  pick.width_m = wg.width_m;
  pick.quality = wg.quality;
  pick.depth_m = static_cast<std::size_t>(best) < detection.depth_m.size()
                     ? detection.depth_m[static_cast<std::size_t>(best)]
                     : std::numeric_limits<double>::quiet_NaN();
  if (frame != nullptr)  // what the camera measured, not the detector's inpainted input
    pick.depth_m = frame->image.at(static_cast<int>(ig.v_px), static_cast<int>(ig.u_px));
  pick.index = best;
  pick.u_px = ig.u_px;
  pick.v_px = ig.v_px;
  pick.image_angle_rad = ig.angle_rad;
  pick.width_px = ig.width_px;
  history_.push_back(pick);
  while (static_cast<int>(history_.size()) > window_) history_.pop_front();

  TrackedGrasp avg = pick;
  avg.surface_m.setZero();
  avg.width_m = 0.0;
  double c2 = 0.0, s2 = 0.0;  // angles average on the double angle (symmetric grasps)
  for (const auto& h : history_) {
    avg.surface_m += h.surface_m;
    avg.width_m += h.width_m;
    c2 += std::cos(2.0 * h.angle_rad);
    s2 += std::sin(2.0 * h.angle_rad);
  }
  const double k = 1.0 / static_cast<double>(history_.size());
  avg.surface_m *= k;
  avg.width_m *= k;
  avg.angle_rad = ggtwin::wrap_grasp_angle(0.5 * std::atan2(s2, c2));
  return avg;
}

}  // namespace closed_loop
