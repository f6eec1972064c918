#include <gtest/gtest.h>

#include "ggtwin/error.h"
#include "ggtwin/grasp_detector.h"

namespace ggtwin {
namespace {

Detection numbered(int n) {
  Detection d;
  for (int i = 0; i < n; ++i) {
    ImageGrasp g;
    g.u_px = i;
    WorldGrasp w;
    w.quality = i;
    d.image_grasps.push_back(g);
    d.world_grasps.push_back(w);
    d.depth_m.push_back(i);
  }
  return d;
}

TEST(GraspOrder, MovesFlaggedGraspsLastKeepingEachGroupsOrder) {
  Detection d = numbered(5);
  move_flagged_grasps_last(d, {true, false, true, false, false});
  const std::vector<double> want = {1, 3, 4, 0, 2};
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(d.image_grasps[i].u_px, want[i]);
    EXPECT_EQ(d.world_grasps[i].quality, want[i]);  // the lists move together
    EXPECT_EQ(d.depth_m[i], want[i]);
  }
}

TEST(GraspOrder, RefusesFlagsOfAnotherLength) {
  Detection d = numbered(3);
  EXPECT_THROW(move_flagged_grasps_last(d, {true}), InputError);
}

}  // namespace
}  // namespace ggtwin
