// Sensor figures measured from frames alone: holes, hole patches, noise from second
// differences, the depth step and flying pixels, on hand-made frames with known values.
#include "ggtwin/depth_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ggtwin {
namespace {

TEST(DepthStatistics, HoleFractionAndPatchesAreCounted) {
  DepthImage d(100, 50, 0.5f);
  for (int v = 10; v < 20; ++v)
    for (int u = 10; u < 30; ++u) d.at(v, u) = NAN;  // one 200 px patch
  d.at(40, 80) = 0.0f;                               // one 1 px hole (zero is invalid)
  d.at(41, 81) = NAN;                                // diagonal neighbour: the same patch
  DepthStatistics s;
  s.add(d);
  EXPECT_EQ(s.frames, 1u);
  EXPECT_EQ(s.invalid, 202u);
  EXPECT_DOUBLE_EQ(s.hole_fraction(), 202.0 / 5000.0);
  ASSERT_EQ(s.hole_patch_px.size(), 2u);
  EXPECT_DOUBLE_EQ(s.hole_patch_quantile_px(1.0), 200.0);
  EXPECT_DOUBLE_EQ(s.hole_patch_quantile_px(0.0), 2.0);
  EXPECT_NEAR(s.hole_share_in_patches_of(100), 200.0 / 202.0, 1e-12);
}

TEST(DepthStatistics, NoiseOnATiltedPlaneIsRecoveredPerDepthBin) {
  std::mt19937 rng(4);
  std::normal_distribution<float> n(0.0f, 0.001f);
  DepthStatistics s;
  for (int f = 0; f < 2; ++f) {
    DepthImage d(200, 200);
    for (int v = 0; v < 200; ++v)
      for (int u = 0; u < 200; ++u) d.at(v, u) = 0.52f + 0.0002f * u + 0.0001f * v + n(rng);
    s.add(d);
  }
  EXPECT_EQ(s.frames, 2u);
  // 0.52-0.58 m: all in the 0.5-0.6 m bin.
  EXPECT_NEAR(s.noise_sigma_m(5), 0.001, 0.00005);
  EXPECT_TRUE(std::isnan(s.noise_sigma_m(4)));
  EXPECT_EQ(s.flying, 0u);
}

TEST(DepthStatistics, EdgesAreNotNoiseAndMixedEdgePixelsAreFlying) {
  DepthImage d(100, 40, 0.6f);
  for (int v = 0; v < 40; ++v) {
    for (int u = 50; u < 100; ++u) d.at(v, u) = 0.5f;  // a 100 mm step
    d.at(v, 50) = 0.55f;                               // read between the two surfaces
  }
  DepthStatistics s;
  s.add(d);
  EXPECT_EQ(s.flying, 40u);
  EXPECT_NEAR(s.flying_fraction(), 40.0 / 4000.0, 1e-12);
  EXPECT_NEAR(s.noise_sigma_m(5), 0.0, 1e-6);  // the step itself is left out
  EXPECT_NEAR(s.noise_sigma_m(6), 0.0, 1e-6);
}

TEST(DepthStatistics, TheDepthStepIsTheQuantisationUnit) {
  DepthImage d(300, 20);
  for (int v = 0; v < 20; ++v)
    for (int u = 0; u < 300; ++u) d.at(v, u) = 0.5f + 0.001f * static_cast<float>(u / 3);
  DepthStatistics s;
  s.add(d);
  EXPECT_NEAR(s.depth_step_m(), 0.001, 2e-6);
  EXPECT_NEAR(s.depth_quantile_m(0.0), 0.5, 1e-6);
  DepthStatistics a, b;
  a.add(d);
  b.merge(a);
  b.merge(a);
  EXPECT_EQ(b.frames, 2u);
  EXPECT_EQ(b.pixels, 2 * a.pixels);
  EXPECT_NEAR(b.depth_step_m(), 0.001, 2e-6);
}

}  // namespace
}  // namespace ggtwin
