#include "ggtwin/depth_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace ggtwin {
namespace {

constexpr double kEdgeSecondDifference_m = 0.005;
constexpr double kStepLimit_m = 0.005;
constexpr double kFlyingGap_m = 0.02;
constexpr double kFlyingMargin_m = 0.005;
constexpr std::size_t kMinNoiseSamples = 100;
constexpr std::size_t kDepthSampleStride = 97;

template <typename T>
double quantile(std::vector<T> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto k =
      static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return static_cast<double>(v[k]);
}

}  // namespace

void DepthStatistics::add(const DepthImage& depth) {
  ++frames;
  const int w = depth.width, h = depth.height;
  pixels += static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  cv::Mat holes(h, w, CV_8U);
  std::size_t k = 0;
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const float z = depth.at(r, c);
      const bool ok = DepthImage::valid(z);
      holes.at<unsigned char>(r, c) = ok ? 0 : 1;
      if (!ok) {
        ++invalid;
        continue;
      }
      ++valid;
      if (k++ % kDepthSampleStride == 0) depth_sample_m.push_back(z);
    }
  }
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(holes, labels, stats, centroids, 8, CV_32S);
  for (int i = 1; i < n; ++i)
    hole_patch_px.push_back(static_cast<std::uint32_t>(stats.at<int>(i, cv::CC_STAT_AREA)));

  auto second_diff = [&](float a, float z, float b) {
    if (!DepthImage::valid(a) || !DepthImage::valid(b)) return;
    const double d = static_cast<double>(z) - 0.5 * (static_cast<double>(a) + b);
    if (std::abs(d) > kEdgeSecondDifference_m) return;
    auto& bin = second_difference[static_cast<int>(std::floor(z / bin_width_m))];
    ++bin.first;
    bin.second += d * d;
  };
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const float z = depth.at(r, c);
      if (!DepthImage::valid(z)) continue;
      if (c > 0 && c + 1 < w) {
        const float a = depth.at(r, c - 1), b = depth.at(r, c + 1);
        second_diff(a, z, b);
        if (DepthImage::valid(a) && DepthImage::valid(b) && std::abs(a - b) > kFlyingGap_m) {
          const float lo = std::min(a, b), hi = std::max(a, b);
          if (z > lo + kFlyingMargin_m && z < hi - kFlyingMargin_m) ++flying;
        }
      }
      if (r > 0 && r + 1 < h) second_diff(depth.at(r - 1, c), z, depth.at(r + 1, c));
      if (c + 1 < w) {
        const float b = depth.at(r, c + 1);
        if (DepthImage::valid(b) && b != z && std::abs(b - z) < kStepLimit_m)
          ++steps_um[std::llround(std::abs(static_cast<double>(b) - z) * 1e6)];
      }
    }
  }
}

void DepthStatistics::merge(const DepthStatistics& o) {
  frames += o.frames;
  pixels += o.pixels;
  invalid += o.invalid;
  valid += o.valid;
  flying += o.flying;
  hole_patch_px.insert(hole_patch_px.end(), o.hole_patch_px.begin(), o.hole_patch_px.end());
  for (const auto& [bin, v] : o.second_difference) {
    second_difference[bin].first += v.first;
    second_difference[bin].second += v.second;
  }
  for (const auto& [step, count] : o.steps_um) steps_um[step] += count;
  depth_sample_m.insert(depth_sample_m.end(), o.depth_sample_m.begin(), o.depth_sample_m.end());
}

double DepthStatistics::hole_fraction() const {
  return pixels > 0 ? static_cast<double>(invalid) / static_cast<double>(pixels) : 0.0;
}

double DepthStatistics::hole_patch_quantile_px(double q) const {
  return hole_patch_px.empty() ? 0.0 : quantile(hole_patch_px, q);
}

double DepthStatistics::hole_share_in_patches_of(std::size_t min_px) const {
  std::size_t in = 0;
  for (const std::uint32_t s : hole_patch_px)
    if (s >= min_px) in += s;
  return invalid > 0 ? static_cast<double>(in) / static_cast<double>(invalid) : 0.0;
}

double DepthStatistics::flying_fraction() const {
  return valid > 0 ? static_cast<double>(flying) / static_cast<double>(valid) : 0.0;
}

double DepthStatistics::noise_sigma_m(int bin) const {
  const auto it = second_difference.find(bin);
  if (it == second_difference.end() || it->second.first < kMinNoiseSamples)
    return std::numeric_limits<double>::quiet_NaN();
  return std::sqrt(it->second.second / static_cast<double>(it->second.first) / 1.5);
}

double DepthStatistics::depth_step_m() const {
  std::int64_t best = -1;
  std::size_t best_count = 0;
  for (const auto& [step, count] : steps_um) {
    if (count > best_count) {
      best = step;
      best_count = count;
    }
  }
  return best < 0 ? std::numeric_limits<double>::quiet_NaN() : static_cast<double>(best) * 1e-6;
}

double DepthStatistics::depth_quantile_m(double q) const { return quantile(depth_sample_m, q); }

}  // namespace ggtwin
