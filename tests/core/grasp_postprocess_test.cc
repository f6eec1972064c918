#include "ggtwin/grasp_postprocess.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ggtwin {
namespace {

RawGraspMaps random_raw(int size, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  RawGraspMaps r;
  r.size = size;
  const std::size_t n = static_cast<std::size_t>(size * size);
  for (auto* v : {&r.q, &r.cos2phi, &r.sin2phi, &r.width}) {
    v->resize(n);
    for (float& x : *v) x = u(rng);
  }
  return r;
}

TEST(GraspPostprocess, UnfilteredAngleIsHalfAtan2AndWidthIsScaled) {
  const RawGraspMaps raw = random_raw(64, 1);
  PostprocessOptions o;
  o.q_sigma_px = o.angle_sigma_px = o.width_sigma_px = 0.0;
  const GraspMap m = postprocess(raw, o);
  for (std::size_t i = 0; i < raw.q.size(); ++i) {
    const double want = 0.5 * std::atan2(raw.sin2phi[i], raw.cos2phi[i]);
    ASSERT_NEAR(m.angle_rad[i], want, 2e-4) << i;  // cv::phase's stated accuracy
    ASSERT_FLOAT_EQ(m.width_px[i], 150.0f * raw.width[i]);
    ASSERT_FLOAT_EQ(m.quality[i], raw.q[i]);
  }
}

TEST(GraspPostprocess, GaussianFilteringSmoothsQualityAndKeepsAFlatMapFlat) {
  RawGraspMaps raw = random_raw(64, 2);
  std::fill(raw.width.begin(), raw.width.end(), 0.2f);
  const GraspMap m = postprocess(raw, PostprocessOptions{});
  for (float w : m.width_px) ASSERT_NEAR(w, 30.0f, 1e-4f);  // replicate border: flat stays flat
  double var_raw = 0, var_filtered = 0;
  for (std::size_t i = 0; i < raw.q.size(); ++i) {
    var_raw += raw.q[i] * raw.q[i];
    var_filtered += m.quality[i] * m.quality[i];
  }
  EXPECT_LT(var_filtered, 0.1 * var_raw);
}

TEST(GraspRanking, BestIsTheGlobalMaximumThenLocalMaxima) {
  GraspMap m(50);
  m.quality[m.index(1, 1)] = 0.95f;  // global max, inside the border
  m.quality[m.index(25, 25)] = 0.8f;
  m.quality[m.index(25, 40)] = 0.6f;
  m.angle_rad[m.index(25, 25)] = 0.3f;
  m.width_px[m.index(25, 25)] = 20.0f;
  PeakOptions o;
  o.min_distance = 5;
  o.max_peaks = 3;
  const auto g = grasps_from_map(m, o);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].v_px, 1);
  EXPECT_EQ(g[0].u_px, 1);
  EXPECT_EQ(g[1].v_px, 25);
  EXPECT_EQ(g[1].u_px, 25);
  EXPECT_FLOAT_EQ(static_cast<float>(g[1].angle_rad), 0.3f);
  EXPECT_FLOAT_EQ(static_cast<float>(g[1].width_px), 20.0f);
  EXPECT_EQ(g[2].u_px, 40);
}

}  // namespace
}  // namespace ggtwin
