// Role "detector": one depth frame in, a grasp map and ranked grasps out.
#pragma once

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "ggtwin/depth_frame.h"
#include "ggtwin/grasp.h"
#include "ggtwin/grasp_map.h"
#include "ggtwin/grasp_postprocess.h"
#include "ggtwin/plugin.h"

namespace ggtwin {

// What a detector's geometric checks found of a grasp, where it checks (logs and
// failure analysis: was a grasp that hit the object on the way down seen to?).
enum class GraspVerdict {
  unchecked,       // the detector checks nothing, or could not (no pose, not looking down)
  fits,            // the fingers open around it and come down clear
  too_wide,        // more object across it than the fingers open to
  finger_blocked,  // something under a finger stands higher than its tip
  on_table,        // the grasp point is the bare table
};
const char* to_string(GraspVerdict verdict);

struct GraspCheck {
  GraspVerdict verdict = GraspVerdict::unchecked;
  // NaN where not measured. The object across the closing axis around the grasp; the
  // highest surface under either finger above its tip (-inf: nothing there); how far
  // the grasp point stands above where the tips stop.
  double object_extent_m = std::numeric_limits<double>::quiet_NaN();
  double finger_excess_m = std::numeric_limits<double>::quiet_NaN();
  double finger_grip_m = std::numeric_limits<double>::quiet_NaN();
};

struct Detection {
  GraspMap map;      // over the detector's input crop
  RawGraspMaps raw;  // unfiltered network heads, where a network made them
  int crop_row0 = 0, crop_col0 = 0, crop_size = 0;  // the map's window in the frame, px
  std::vector<ImageGrasp> image_grasps;             // best first, in the frame's pixel coordinates
  std::vector<WorldGrasp> world_grasps;             // same order, in the base frame
  std::vector<double> depth_m;                      // depth used for each grasp's back-projection
  std::vector<GraspCheck> checks;                   // same order; empty where nothing is checked
  std::map<std::string, double> stage_ms;           // latency per stage, for benchmarks and logs
};

// Reorders a detection's grasps (image, world, depth and checks together) by rank,
// lowest first, grasps of equal rank keeping their order. `rank` has one entry per
// grasp; `checks` is empty or has one too.
void order_grasps_by_rank(Detection& detection, const std::vector<int>& rank);

class GraspDetector : public Plugin {
 public:
  ~GraspDetector() override;
  // Throws InputError for frames it cannot use (empty, all invalid).
  virtual Detection detect(const DepthFrame& frame) = 0;
};

}  // namespace ggtwin
