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

TEST(GraspOrder, PutsLowerRanksFirstKeepingEachRanksOrder) {
  Detection d = numbered(6);
  order_grasps_by_rank(d, {1, 0, 2, 0, 1, 0});
  const std::vector<double> want = {1, 3, 5, 0, 4, 2};
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(d.image_grasps[i].u_px, want[i]);
    EXPECT_EQ(d.world_grasps[i].quality, want[i]);  // the lists move together
    EXPECT_EQ(d.depth_m[i], want[i]);
  }
}

TEST(GraspOrder, MovesTheChecksWithTheirGrasps) {
  Detection d = numbered(3);
  d.checks = {{GraspVerdict::too_wide}, {GraspVerdict::fits}, {GraspVerdict::on_table}};
  order_grasps_by_rank(d, {1, 0, 2});
  EXPECT_EQ(d.image_grasps[0].u_px, 1);
  EXPECT_EQ(d.checks[0].verdict, GraspVerdict::fits);
  EXPECT_EQ(d.checks[1].verdict, GraspVerdict::too_wide);
  EXPECT_STREQ(to_string(d.checks[2].verdict), "on_table");
}

TEST(GraspOrder, RefusesRanksOfAnotherLength) {
  Detection d = numbered(3);
  EXPECT_THROW(order_grasps_by_rank(d, {1}), InputError);
  d.checks = {{GraspVerdict::fits}};
  EXPECT_THROW(order_grasps_by_rank(d, {0, 0, 0}), InputError);
}

}  // namespace
}  // namespace ggtwin
