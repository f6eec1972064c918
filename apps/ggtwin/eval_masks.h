// `ggtwin eval --dataset masks:DIR`: the detector plugin on real depth frames with object
// masks; per frame whether the best grasp (and any of the top K) lands on the object
// and fits the hand's opening there (ggtwin/grasp_on_mask.h).
#pragma once

#include <string>

#include "ggtwin/grasp_on_mask.h"

namespace ggtwin::cli {

struct MaskEvalArgs {
  std::string model;    // empty: the detector's default
  std::string dir;      // the frame folders
  std::string out_dir;  // overlay PNGs and results.json here, when set
  int top = 3;
  int crop_px = 400;
  int threads = 2;
  double tolerance_px = GraspOnMaskOptions{}.tolerance_px;
  double opening_m = GraspOnMaskOptions{}.opening_m;
  bool json = false;
};

int run_mask_eval(const MaskEvalArgs& args);

}  // namespace ggtwin::cli
