#include "ggtwin/quality_plateau.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ggtwin/grasp_postprocess.h"

namespace ggtwin {
namespace {

constexpr int kSize = 60;

// A disc of radius r at (row, col), Q = 0.9 on it with a slightly higher spot at
// (peak_row, peak_col): the shape of Q over a ball.
std::vector<float> disc_with_spot(int row, int col, double r, int peak_row, int peak_col) {
  std::vector<float> q(kSize * kSize, 0.05f);
  for (int v = 0; v < kSize; ++v)
    for (int u = 0; u < kSize; ++u)
      if (std::hypot(v - row, u - col) <= r) q[v * kSize + u] = 0.9f;
  q[peak_row * kSize + peak_col] = 0.95f;
  return q;
}

TEST(QualityPlateau, MovesAPeakOnAFlatDiscToTheDiscCentre) {
  const std::vector<float> q = disc_with_spot(30, 25, 12.0, 22, 33);
  const PlateauCentre c = QualityPlateaus(q.data(), kSize, kSize).centre(22, 33, 0.9f);
  EXPECT_EQ(c.row, 30);
  EXPECT_EQ(c.col, 25);
  EXPECT_GT(c.pixels, 400);
}

TEST(QualityPlateau, LeavesAPeakAloneWhenThePlateauIsNarrowerThanTheFraction) {
  // The disc is below 0.9 x 0.95: the plateau is the spot itself.
  std::vector<float> q = disc_with_spot(30, 25, 12.0, 22, 33);
  const PlateauCentre c = QualityPlateaus(q.data(), kSize, kSize).centre(22, 33, 0.99f);
  EXPECT_EQ(c.row, 22);
  EXPECT_EQ(c.col, 33);
  EXPECT_EQ(c.pixels, 1);
}

TEST(QualityPlateau, KeepsThePeakWhenTheCentroidFallsOffARing) {
  // The wall of a roll of tape: the centroid is the empty middle.
  std::vector<float> q(kSize * kSize, 0.05f);
  for (int v = 0; v < kSize; ++v)
    for (int u = 0; u < kSize; ++u) {
      const double d = std::hypot(v - 30, u - 30);
      if (d >= 15.0 && d <= 19.0) q[v * kSize + u] = 0.9f;
    }
  const PlateauCentre c = QualityPlateaus(q.data(), kSize, kSize).centre(30, 47, 0.9f);
  EXPECT_EQ(c.row, 30);
  EXPECT_EQ(c.col, 47);
  EXPECT_GT(c.pixels, 300);
}

TEST(QualityPlateau, RemembersWhichPixelsItsPlateausCovered) {
  const std::vector<float> q = disc_with_spot(30, 25, 12.0, 22, 33);
  QualityPlateaus p(q.data(), kSize, kSize);
  EXPECT_FALSE(p.covered(30, 25));
  p.centre(22, 33, 0.9f);
  EXPECT_TRUE(p.covered(30, 25));
  EXPECT_TRUE(p.covered(40, 25));
  EXPECT_FALSE(p.covered(5, 5));
  EXPECT_FALSE(p.covered(-1, 5));
}

TEST(QualityPlateau, RejectsAPeakOutsideTheMap) {
  const std::vector<float> q(kSize * kSize, 1.0f);
  const PlateauCentre c = QualityPlateaus(q.data(), kSize, kSize).centre(-1, 5, 0.9f);
  EXPECT_EQ(c.row, -1);
  EXPECT_EQ(c.pixels, 0);
}

GraspMap map_of(const std::vector<float>& q) {
  GraspMap m(kSize);
  m.quality = q;
  for (std::size_t i = 0; i < q.size(); ++i) {
    m.angle_rad[i] = 0.1f;
    m.width_px[i] = static_cast<float>(i % kSize);  // width encodes the column
  }
  return m;
}

TEST(GraspsFromMap, PlateauFractionTakesTheGraspAtThePlateauCentre) {
  const GraspMap m = map_of(disc_with_spot(30, 25, 12.0, 22, 33));
  PeakOptions o;
  o.min_distance = 3;
  o.max_peaks = 3;
  const std::vector<ImageGrasp> argmax = grasps_from_map(m, o);
  ASSERT_FALSE(argmax.empty());
  EXPECT_EQ(argmax.front().v_px, 22);
  EXPECT_EQ(argmax.front().u_px, 33);
  o.plateau_fraction = 0.9f;
  const std::vector<ImageGrasp> centred = grasps_from_map(m, o);
  ASSERT_FALSE(centred.empty());
  EXPECT_EQ(centred.front().v_px, 30);
  EXPECT_EQ(centred.front().u_px, 25);
  EXPECT_FLOAT_EQ(centred.front().width_px, 25.0f);  // the maps are read at the centre
  EXPECT_FLOAT_EQ(centred.front().quality, 0.9f);
}

TEST(GraspsFromMap, PeaksOnOnePlateauGiveOneGrasp) {
  std::vector<float> q = disc_with_spot(30, 25, 12.0, 22, 33);
  q[38 * kSize + 20] = 0.94f;  // a second local maximum on the same disc
  std::vector<float> far = disc_with_spot(10, 50, 4.0, 10, 50);
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = std::max(q[i], far[i] * 0.8f);
  PeakOptions o;
  o.min_distance = 3;
  o.max_peaks = 3;
  o.plateau_fraction = 0.9f;
  const std::vector<ImageGrasp> g = grasps_from_map(map_of(q), o);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].v_px, 30);
  EXPECT_EQ(g[0].u_px, 25);
  EXPECT_EQ(g[1].v_px, 10);
  EXPECT_EQ(g[1].u_px, 50);
  o.plateau_fraction = 0.0f;
  EXPECT_EQ(grasps_from_map(map_of(q), o).size(), 3u);
}

}  // namespace
}  // namespace ggtwin
