// The SR300 imperfection model (sr300_model.h).
#include "ggtwin/sim/sr300_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

namespace ggtwin::sim {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::uint64_t frame_key(std::uint64_t seed, std::uint64_t frame_index, std::uint64_t stream) {
  return splitmix64(splitmix64(seed ^ 0x5352333030ull) ^ splitmix64(frame_index * 4 + stream));
}

// Unit variance, zero mean: (sum of four 16-bit uniforms - 2) * sqrt(3).
float unit_noise(std::uint64_t h) {
  constexpr float scale = 1.0f / 65536.0f;
  const float s = (static_cast<float>(h & 0xFFFF) + static_cast<float>((h >> 16) & 0xFFFF) +
                   static_cast<float>((h >> 32) & 0xFFFF) + static_cast<float>(h >> 48) + 2.0f) *
                  scale;
  return (s - 2.0f) * 1.7320508f;
}

}  // namespace

Sr300Options Sr300Options::ideal() {
  Sr300Options o;
  o.noise = false;
  o.depth_unit_m = 0.0;
  o.edge_invalidation = false;
  o.projector_shadow = false;
  return o;
}

Sr300Options Sr300Options::from_params(const Params& p) {
  Sr300Options o = p.get_bool("imperfections", true) ? Sr300Options{} : ideal();
  o.min_range_m = p.get_double("min_range_m", o.min_range_m);
  o.max_range_m = p.get_double("max_range_m", o.max_range_m);
  o.noise = p.get_bool("noise", o.noise);
  o.noise_sigma_base_m = p.get_double("noise_sigma_base_m", o.noise_sigma_base_m);
  o.noise_sigma_quadratic_per_m2 =
      p.get_double("noise_sigma_quadratic_per_m2", o.noise_sigma_quadratic_per_m2);
  o.depth_unit_m = p.get_double("depth_unit_m", o.depth_unit_m);
  o.edge_invalidation = p.get_bool("edge_invalidation", o.edge_invalidation);
  o.edge_threshold_m = p.get_double("edge_threshold_m", o.edge_threshold_m);
  o.edge_width_px = static_cast<int>(p.get_int("edge_width_px", o.edge_width_px));
  o.projector_shadow = p.get_bool("projector_shadow", o.projector_shadow);
  o.emitter_baseline_m = p.get_double("emitter_baseline_m", o.emitter_baseline_m);
  o.drop_probability = p.get_double("drop_probability", o.drop_probability);
  o.threads = static_cast<int>(p.get_int("model_threads", o.threads));
  if (o.threads != 1 && o.threads != 2) p.fail("model_threads", "must be 1 or 2");
  o.latency_s = p.get_double("latency_s", o.latency_s);
  if (!(o.min_range_m >= 0.0)) p.fail("min_range_m", "must be >= 0");
  if (!(o.max_range_m > o.min_range_m)) p.fail("max_range_m", "must be above min_range_m");
  if (!(o.noise_sigma_base_m >= 0.0)) p.fail("noise_sigma_base_m", "must be >= 0");
  if (!(o.noise_sigma_quadratic_per_m2 >= 0.0))
    p.fail("noise_sigma_quadratic_per_m2", "must be >= 0");
  if (!(o.depth_unit_m >= 0.0)) p.fail("depth_unit_m", "must be >= 0 (0: no quantisation)");
  if (!(o.edge_threshold_m > 0.0)) p.fail("edge_threshold_m", "must be positive");
  if (o.edge_width_px < 1 || o.edge_width_px > 16) p.fail("edge_width_px", "must be in 1..16");
  if (!std::isfinite(o.emitter_baseline_m) || std::abs(o.emitter_baseline_m) > 0.5)
    p.fail("emitter_baseline_m", "must be within +-0.5 m");
  if (!(o.drop_probability >= 0.0 && o.drop_probability <= 1.0))
    p.fail("drop_probability", "must be in [0, 1]");
  if (!(o.latency_s >= 0.0)) p.fail("latency_s", "must be >= 0");
  return o;
}

bool sr300_frame_dropped(const Sr300Options& o, std::uint64_t seed, std::uint64_t frame_index) {
  if (o.drop_probability <= 0.0) return false;
  const double u = static_cast<double>(frame_key(seed, frame_index, 1) >> 11) * 0x1.0p-53;
  return u < o.drop_probability;
}

DepthImage apply_sr300_model(const RenderedDepth& clean, const CameraIntrinsics& k,
                             const Sr300Options& o, std::uint64_t seed, std::uint64_t frame_index) {
  const int W = clean.depth.width, H = clean.depth.height;
  const std::size_t N = clean.depth.depth_m.size();
  const float* z = clean.depth.depth_m.data();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto at = [W](int v, int u) { return static_cast<std::size_t>(v) * W + u; };
  // Every pass writes only the pixels of its own rows (gather form), so rows are split
  // between two threads.
  auto parallel_rows = [H, &o](auto&& f) {
    if (o.threads < 2) {
      f(0, H);
      return;
    }
    const int mid = H / 2;
    std::thread t([&] { f(mid, H); });
    f(0, mid);
    t.join();
  };

  // 1. Discontinuities: a pixel with a 4-neighbour across a jump (or empty while it is
  // not), then dilated to edge_width_px.
  std::vector<std::uint8_t> edge(o.edge_invalidation ? N : 0, 0);
  if (o.edge_invalidation) {
    const auto thr = static_cast<float>(o.edge_threshold_m);
    auto jump = [&](float a, float b) {
      const bool va = std::isfinite(a), vb = std::isfinite(b);
      return va != vb || (va && std::abs(a - b) > thr);
    };
    parallel_rows([&](int r0, int r1) {
      for (int v = r0; v < r1; ++v)
        for (int u = 0; u < W; ++u) {
          const float c = z[at(v, u)];
          edge[at(v, u)] =
              (u > 0 && jump(c, z[at(v, u - 1)])) || (u + 1 < W && jump(c, z[at(v, u + 1)])) ||
              (v > 0 && jump(c, z[at(v - 1, u)])) || (v + 1 < H && jump(c, z[at(v + 1, u)]));
        }
    });
  }
  const int r = o.edge_width_px - 1;
  const bool shadow = o.projector_shadow && o.emitter_baseline_m != 0.0;
  const double fb = k.fx * o.emitter_baseline_m;
  const bool right = o.emitter_baseline_m > 0.0;
  const std::uint64_t key = frame_key(seed, frame_index, 0);
  const auto lo = static_cast<float>(o.min_range_m), hi = static_cast<float>(o.max_range_m);
  const auto s0 = static_cast<float>(o.noise_sigma_base_m);
  const auto s2 = static_cast<float>(o.noise_sigma_quadratic_per_m2);
  const auto unit = static_cast<float>(o.depth_unit_m);
  const float inv_unit = unit > 0.0f ? 1.0f / unit : 0.0f;
  const bool has_mask = clean.no_return.size() == N;
  DepthImage out(W, H);

  parallel_rows([&](int r0, int r1) {
    std::vector<std::uint8_t> bad(static_cast<std::size_t>(W));
    for (int v = r0; v < r1; ++v) {
      std::fill(bad.begin(), bad.end(), 0);
      if (o.edge_invalidation) {
        for (int u = 0; u < W; ++u) {
          if (r == 0) {
            bad[u] = edge[at(v, u)];
            continue;
          }
          bool any = false;
          for (int dv = std::max(-r, -v); dv <= std::min(r, H - 1 - v) && !any; ++dv)
            for (int du = std::max(-r, -u); du <= std::min(r, W - 1 - u) && !any; ++du)
              any = edge[at(v + dv, u + du)] != 0;
          bad[u] = any;
        }
      }
      if (shadow) {
        // Emitter column of each pixel's surface point: u_e = u - fx b / z. Scanning away
        // from the emitter, u_e must keep falling (b > 0) or rising (b < 0); a pixel whose
        // u_e passes the extreme seen so far is behind a surface nearer the emitter.
        double extreme = right ? std::numeric_limits<double>::infinity()
                               : -std::numeric_limits<double>::infinity();
        for (int i = 0; i < W; ++i) {
          const int u = right ? W - 1 - i : i;
          const float d = z[at(v, u)];
          if (!std::isfinite(d)) continue;
          const double ue = u - fb / d;
          if (right ? ue > extreme : ue < extreme)
            bad[u] = 1;
          else
            extreme = ue;
        }
      }
      // 2.-3. Range, no return, noise, quantisation.
      for (int u = 0; u < W; ++u) {
        const std::size_t i = at(v, u);
        float d = z[i];
        if (!(d >= lo && d <= hi) || bad[u] || (has_mask && clean.no_return[i])) {
          out.depth_m[i] = nan;
          continue;
        }
        if (o.noise) d += (s0 + s2 * d * d) * unit_noise(splitmix64(key + i));
        if (unit > 0.0f)
          d = static_cast<float>(static_cast<std::int32_t>(d * inv_unit + 0.5f)) * unit;
        out.depth_m[i] = d;
      }
    }
  });
  return out;
}

}  // namespace ggtwin::sim
