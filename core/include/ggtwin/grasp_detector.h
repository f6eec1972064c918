// Role "detector": one depth frame in, a grasp map and ranked grasps out.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ggtwin/depth_frame.h"
#include "ggtwin/grasp.h"
#include "ggtwin/grasp_map.h"
#include "ggtwin/grasp_postprocess.h"
#include "ggtwin/plugin.h"

namespace ggtwin {

struct Detection {
  GraspMap map;      // over the detector's input crop
  RawGraspMaps raw;  // unfiltered network heads, where a network made them
  int crop_row0 = 0, crop_col0 = 0, crop_size = 0;  // the map's window in the frame, px
  std::vector<ImageGrasp> image_grasps;             // best first, in the frame's pixel coordinates
  std::vector<WorldGrasp> world_grasps;             // same order, in the base frame
  std::vector<double> depth_m;                      // depth used for each grasp's back-projection
  std::map<std::string, double> stage_ms;           // latency per stage, for benchmarks and logs
};

// Reorders a detection's grasps (image, world and depth together) by rank, lowest
// first, grasps of equal rank keeping their order. `rank` has one entry per grasp.
void order_grasps_by_rank(Detection& detection, const std::vector<int>& rank);

class GraspDetector : public Plugin {
 public:
  ~GraspDetector() override;
  // Throws InputError for frames it cannot use (empty, all invalid).
  virtual Detection detect(const DepthFrame& frame) = 0;
};

}  // namespace ggtwin
