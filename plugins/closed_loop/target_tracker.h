// The closed loop's choice of grasp on each frame (paper Sec. V-E2): among the
// detector's highest local maxima keep the one nearest, in image coordinates, to the
// previous choice (the global maximum on the first frame), so that similar grasps do
// not make the target jump; then a moving average of the last few choices. Grasps the
// detector flagged (GraspCheck) are left out while any of the maxima fits.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <optional>

#include "ggtwin/grasp_detector.h"

namespace closed_loop {

struct TrackedGrasp {
  Eigen::Vector3d surface_m = Eigen::Vector3d::Zero();  // base frame, averaged
  double angle_rad = 0.0;                               // averaged on the double angle
  double width_m = 0.0;
  double depth_m = 0.0;  // camera-to-surface distance of the latest choice
  double quality = 0.0;
  int index = 0;              // which of the detection's grasps was chosen
  double u_px = 0, v_px = 0;  // the latest choice in its frame
  double image_angle_rad = 0, width_px = 0;
};

class TargetTracker {
 public:
  // Grasps below `min_quality` never become the target: when the object leaves the
  // view, the best of an empty table must not lead the arm away.
  TargetTracker(int candidates, int average_over, double min_quality = 0.0)
      : candidates_(candidates), window_(average_over), min_quality_(min_quality) {}
  void reset();
  // Picks from `detection` and returns the smoothed target, or nothing when the
  // detection holds no grasp good enough (the previous target then stands).
  // With `frame`, a grasp whose pixel has no valid depth in the frame itself (closer
  // than the camera's minimum range, a shadow) is not trusted: the detector saw an
  // inpainted guess there.
  std::optional<TrackedGrasp> update(const ggtwin::Detection& detection,
                                     const ggtwin::DepthFrame* frame = nullptr);
  [[nodiscard]] bool has_target() const { return !history_.empty(); }

 private:
  int candidates_;
  int window_;
  double min_quality_;
  std::optional<Eigen::Vector2d> last_px_;
  std::deque<TrackedGrasp> history_;
};

}  // namespace closed_loop
