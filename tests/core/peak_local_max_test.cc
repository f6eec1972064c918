#include "ggtwin/peak_local_max.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace ggtwin {
namespace {

// Straight from the definition: a pixel is a peak if no pixel of its window is larger,
// it exceeds the threshold and it is off the border; then greedy spacing by value.
std::vector<Peak> brute_force(const std::vector<float>& q, int rows, int cols,
                              const PeakOptions& o) {
  std::vector<Peak> c;
  const int b = o.exclude_border < 0 ? o.min_distance : o.exclude_border;
  for (int r = 0; r < rows; ++r) {
    for (int k = 0; k < cols; ++k) {
      if (r < b || k < b || r >= rows - b || k >= cols - b) continue;
      const float v = q[static_cast<std::size_t>(r * cols + k)];
      if (!(v > o.threshold)) continue;
      bool is_max = true;
      for (int dr = -o.min_distance; dr <= o.min_distance && is_max; ++dr)
        for (int dk = -o.min_distance; dk <= o.min_distance; ++dk) {
          const int rr = r + dr, kk = k + dk;
          if (rr < 0 || kk < 0 || rr >= rows || kk >= cols) continue;
          if (q[static_cast<std::size_t>(rr * cols + kk)] > v) {
            is_max = false;
            break;
          }
        }
      if (is_max) c.push_back({r, k, v});
    }
  }
  std::stable_sort(c.begin(), c.end(),
                   [](const Peak& a, const Peak& p) { return a.value > p.value; });
  std::vector<Peak> out;
  for (const Peak& p : c) {
    bool ok = true;
    for (const Peak& a : out)
      ok = ok && std::max(std::abs(a.row - p.row), std::abs(a.col - p.col)) > o.min_distance;
    if (ok) out.push_back(p);
    if (static_cast<int>(out.size()) == o.max_peaks) break;
  }
  return out;
}

TEST(PeakLocalMax, MatchesBruteForceOnRandomSmoothMaps) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int trial = 0; trial < 20; ++trial) {
    const int rows = 40 + trial, cols = 50;
    std::vector<float> q(static_cast<std::size_t>(rows * cols));
    // Sum of random bumps: many local maxima, few ties.
    std::vector<std::array<float, 3>> bumps(12);
    for (auto& b : bumps) b = {u(rng) * rows, u(rng) * cols, u(rng)};
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        float v = 0;
        for (auto& b : bumps)
          v += b[2] * std::exp(-((r - b[0]) * (r - b[0]) + (c - b[1]) * (c - b[1])) / 20.0f);
        q[static_cast<std::size_t>(r * cols + c)] = v;
      }
    PeakOptions o;
    o.min_distance = 1 + trial % 6;
    o.threshold = 0.05f * static_cast<float>(trial % 4);
    o.max_peaks = 1 + trial % 7;
    const auto got = peak_local_max(q.data(), rows, cols, o);
    const auto want = brute_force(q, rows, cols, o);
    ASSERT_EQ(got.size(), want.size()) << "trial " << trial;
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].row, want[i].row) << "trial " << trial << " peak " << i;
      EXPECT_EQ(got[i].col, want[i].col) << "trial " << trial << " peak " << i;
    }
  }
}

TEST(PeakLocalMax, ExcludesBorderAndThreshold) {
  std::vector<float> q(20 * 20, 0.0f);
  q[2 * 20 + 2] = 0.9f;     // within the 3 px border
  q[10 * 20 + 10] = 0.05f;  // below threshold
  q[12 * 20 + 5] = 0.5f;
  PeakOptions o;
  o.min_distance = 3;
  o.threshold = 0.1f;
  const auto p = peak_local_max(q.data(), 20, 20, o);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].row, 12);
  EXPECT_EQ(p[0].col, 5);
}

TEST(PeakLocalMax, PlateauOfEqualValuesYieldsOnePeakPerSpacing) {
  std::vector<float> q(30 * 30, 0.0f);
  for (int r = 10; r < 13; ++r)
    for (int c = 10; c < 13; ++c) q[static_cast<std::size_t>(r * 30 + c)] = 1.0f;
  PeakOptions o;
  o.min_distance = 2;
  o.max_peaks = 10;
  const auto p = peak_local_max(q.data(), 30, 30, o);
  ASSERT_EQ(p.size(), 1u);  // raster-first pixel of the plateau; the rest are within 2 px
  EXPECT_EQ(p[0].row, 10);
  EXPECT_EQ(p[0].col, 10);
}

}  // namespace
}  // namespace ggtwin
