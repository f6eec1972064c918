// The random parts of the paper's protocols have the stated properties.
#include "ggtwin/sim/grasp_experiment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ggtwin::sim {
namespace {

TEST(DynamicMovement, EveryDrawMeetsHundredMillimetresAndTwentyFiveDegrees) {
  const Workspace ws;  // 250 x 300 mm around (0.45, 0)
  const MovementOptions o;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    // Start anywhere in the workspace, corners included.
    const Eigen::Vector2d start =
        ws.center_xy_m + Eigen::Vector2d(((seed % 7) / 6.0 - 0.5) * ws.size_xy_m.x(),
                                         ((seed % 11) / 10.0 - 0.5) * ws.size_xy_m.y());
    const PlannedMovement m = plan_movement(o, ws, start, seed);
    ASSERT_GE(m.translation_xy_m.norm(), 0.100 - 1e-12) << "seed " << seed;
    ASSERT_GE(std::abs(m.rotation_rad) * 180.0 / std::numbers::pi, 25.0 - 1e-9) << "seed " << seed;
    ASSERT_TRUE(ws.contains(start + m.translation_xy_m)) << "seed " << seed;
    ASSERT_GE(m.at_s, o.earliest_s);
    ASSERT_LE(m.at_s, o.latest_s);
  }
}

TEST(DynamicMovement, MovesAnObjectAtTheCentroidByTheTranslationAndRotatesIt) {
  PlannedMovement m;
  m.centroid_xy_m = {0.45, 0.0};
  m.translation_xy_m = {0.08, -0.07};
  m.rotation_rad = 0.6;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, 0.02);
  const Eigen::Isometry3d T1 = moved_pose(m, T);
  EXPECT_NEAR((T1.translation() - T.translation()).head<2>().norm(), m.translation_xy_m.norm(),
              1e-12);
  EXPECT_NEAR(T1.translation().z(), 0.02, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(T1.linear()).angle(), 0.6, 1e-9);
}

TEST(DynamicMovement, ImpossibleOptionsAreRefused) {
  MovementOptions o;
  o.min_translation_m = 0.2;
  o.max_translation_m = 0.1;
  EXPECT_THROW(plan_movement(o, Workspace{}, {0.45, 0.0}, 1), std::exception);
}

TEST(KinematicError, EntriesAreZeroMeanWithStandardDeviationSigma) {
  const double sigma = 0.1;
  const int n = 20000;
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero(), sum_sq = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix3d C =
        sample_kinematic_error(sigma, static_cast<std::uint64_t>(i)) - Eigen::Matrix3d::Identity();
    sum += C;
    sum_sq += C.cwiseProduct(C);
  }
  const Eigen::Matrix3d mean = sum / n;
  const Eigen::Matrix3d sd = (sum_sq / n - mean.cwiseProduct(mean)).cwiseSqrt();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_LT(std::abs(mean(r, c)), 4.0 * sigma / std::sqrt(n)) << r << "," << c;
      EXPECT_NEAR(sd(r, c), sigma, 0.03 * sigma) << r << "," << c;
    }
  }
}

TEST(KinematicError, ZeroSigmaIsTheIdentityAndSeedsRepeat) {
  EXPECT_TRUE(sample_kinematic_error(0.0, 5).isIdentity());
  EXPECT_EQ(sample_kinematic_error(0.15, 42), sample_kinematic_error(0.15, 42));
  EXPECT_NE(sample_kinematic_error(0.15, 42), sample_kinematic_error(0.15, 43));
}

TEST(KinematicError, EntriesAreUncorrelated) {
  const int n = 20000;
  double cross = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix3d C =
        sample_kinematic_error(0.1, static_cast<std::uint64_t>(i)) - Eigen::Matrix3d::Identity();
    cross += C(0, 1) * C(1, 0);
  }
  EXPECT_LT(std::abs(cross / n) / (0.1 * 0.1), 0.05);
}

}  // namespace
}  // namespace ggtwin::sim
