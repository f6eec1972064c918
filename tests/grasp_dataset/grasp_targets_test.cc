#include "ggtwin/dataset/grasp_targets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ggtwin::dataset {
namespace {

TEST(GraspTargets, OneRectangleFillsItsCentreThird) {
  // Opening 60 px along u, jaw 20 px: the centre third is u in [90, 110], v in [140, 160].
  const GraspRectangle r{100.0, 150.0, 0.0, 60.0, 20.0};
  const GraspTargets t = make_grasp_targets({r}, 300);
  int covered = 0;
  for (int v = 0; v < 300; ++v) {
    for (int u = 0; u < 300; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * 300 + static_cast<std::size_t>(u);
      const bool inside = u >= 90 && u <= 110 && v >= 140 && v <= 160;
      ASSERT_EQ(t.q[i] == 1.0f, inside) << "u " << u << " v " << v;
      if (inside) {
        ++covered;
        EXPECT_FLOAT_EQ(t.cos2phi[i], 1.0f);
        EXPECT_FLOAT_EQ(t.sin2phi[i], 0.0f);
        EXPECT_FLOAT_EQ(t.width[i], 60.0f / 150.0f);
      } else {
        EXPECT_EQ(t.q[i], 0.0f);
        EXPECT_EQ(t.width[i], 0.0f);
        EXPECT_EQ(t.cos2phi[i], 1.0f);  // angle 0 outside, as the reference
      }
    }
  }
  EXPECT_EQ(covered, 21 * 21);
}

TEST(GraspTargets, AngleAndWidthClipAndLaterRectanglesOverwrite) {
  const double a = std::numbers::pi / 6.0;                 // 30 degrees
  const GraspRectangle wide{50.0, 50.0, a, 240.0, 10.0};   // opening clipped to 150
  const GraspRectangle later{50.0, 50.0, -a, 30.0, 10.0};  // overwrites the centre
  const GraspTargets t = make_grasp_targets({wide, later}, 100);
  const std::size_t centre = 50 * 100 + 50;
  EXPECT_FLOAT_EQ(t.q[centre], 1.0f);
  EXPECT_NEAR(t.cos2phi[centre], std::cos(-2 * a), 1e-6);
  EXPECT_NEAR(t.sin2phi[centre], std::sin(-2 * a), 1e-6);
  EXPECT_NEAR(t.width[centre], 30.0 / 150.0, 1e-6);
  // 30 px out along the wide rectangle's axis: only the wide one covers it (its third
  // is 80 px long), width clipped to 150 -> 1.
  const int u = 50 + static_cast<int>(std::lround(30 * std::cos(a)));
  const int v = 50 - static_cast<int>(std::lround(30 * std::sin(a)));
  const std::size_t i = static_cast<std::size_t>(v) * 100 + static_cast<std::size_t>(u);
  EXPECT_FLOAT_EQ(t.q[i], 1.0f);
  EXPECT_FLOAT_EQ(t.width[i], 1.0f);
  EXPECT_NEAR(t.sin2phi[i], std::sin(2 * a), 1e-6);
}

TEST(GraspTargets, RectanglesOutsideTheImageAreIgnored) {
  const GraspTargets t = make_grasp_targets({{-100.0, -100.0, 0.0, 30.0, 10.0}}, 50);
  for (const float q : t.q) ASSERT_EQ(q, 0.0f);
}

}  // namespace
}  // namespace ggtwin::dataset
