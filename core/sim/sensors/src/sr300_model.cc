// The SR300 imperfection model (sr300_model.h).
#include "ggtwin/sim/sr300_model.h"

#include <algorithm>
#include <bit>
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
// The four are summed as integers and converted once: below 2^24 every partial sum is
// exact in float too, so this is bit-identical to adding them as floats (and the
// conversions were most of the model's time).
float unit_noise(std::uint64_t h) {
  constexpr float scale = 1.0f / 65536.0f;
  const auto sum = static_cast<std::uint32_t>((h & 0xFFFF) + ((h >> 16) & 0xFFFF) +
                                              ((h >> 32) & 0xFFFF) + (h >> 48) + 2);
  const float s = static_cast<float>(static_cast<std::int32_t>(sum)) * scale;
  return (s - 2.0f) * 1.7320508f;
}

// Whether two neighbouring depths lie across a discontinuity: one valid and the other
// not, or both valid and further apart than thr_m. As 0/1, without branches.
std::uint8_t depth_jump(float a, float b, float thr_m) {
  constexpr float kMax = std::numeric_limits<float>::max();
  const bool va = std::abs(a) <= kMax, vb = std::abs(b) <= kMax;  // isfinite, vectorisable
  return static_cast<std::uint8_t>((va != vb) | (va & vb & (std::abs(a - b) > thr_m)));
}

// One row's edge flags e[u]: a jump to the left, right, upper or lower neighbour (up
// and down may be null at the image border). pair is scratch of `width` bytes. A free
// function with restrict pointers: byte stores may alias anything, and in a lambda they
// made the compiler reload every captured value per pixel instead of vectorising.
void mark_edges(const float* __restrict row, const float* __restrict up,
                const float* __restrict down, int width, float thr_m, std::uint8_t* __restrict e,
                std::uint8_t* __restrict pair) {
  if (width <= 0) return;
  if (width == 1) {
    e[0] = 0;
  } else {
    for (int u = 0; u + 1 < width; ++u) pair[u] = depth_jump(row[u], row[u + 1], thr_m);
    e[0] = pair[0];
    for (int u = 1; u + 1 < width; ++u) e[u] = pair[u - 1] | pair[u];
    e[width - 1] = pair[width - 2];
  }
  if (up != nullptr) {
    for (int u = 0; u < width; ++u) e[u] |= depth_jump(row[u], up[u], thr_m);
  }
  if (down != nullptr) {
    for (int u = 0; u < width; ++u) e[u] |= depth_jump(row[u], down[u], thr_m);
  }
}

struct PixelModel {
  std::uint64_t key = 0;  // the frame's noise key
  float lo = 0, hi = 0;   // valid range, m
  float s0 = 0, s2 = 0;   // noise sigma = s0 + s2 z^2
  float unit = 0, inv_unit = 0;
};

// Steps 2-3 on one row: out-of-range or `bad` pixels become NaN, the rest get noise
// (from the pixel's index in the image) and quantisation. Every pixel is computed and
// the invalid ones are replaced, so that the loop has no branches.
template <bool kNoise, bool kQuantise>
[[gnu::always_inline]] inline void finish_row(const float* __restrict z,
                                              const std::uint8_t* __restrict bad, int width,
                                              std::size_t first_index, const PixelModel& p,
                                              float* __restrict out) {
  // Selections as bit masks: GCC if-converts none of the float ternaries here (it saw
  // "control flow in loop" and vectorised nothing).
  const auto nan = std::bit_cast<std::uint32_t>(std::numeric_limits<float>::quiet_NaN());
  const auto one = std::bit_cast<std::uint32_t>(1.0f);
  const PixelModel m = p;  // locals: the stores below cannot alias them
  for (int u = 0; u < width; ++u) {
    const float zu = z[u];
    const std::uint32_t ok =
        0u - static_cast<std::uint32_t>((zu >= m.lo) & (zu <= m.hi) & (bad[u] == 0));
    // Invalid pixels compute on a harmless stand-in (no NaN or overflow in the int cast).
    float d = std::bit_cast<float>((std::bit_cast<std::uint32_t>(zu) & ok) | (one & ~ok));
    if constexpr (kNoise) {
      d += (m.s0 + m.s2 * d * d) * unit_noise(splitmix64(m.key + first_index + u));
    }
    if constexpr (kQuantise) {
      d = static_cast<float>(static_cast<std::int32_t>(d * m.inv_unit + 0.5f)) * m.unit;
    }
    out[u] = std::bit_cast<float>((std::bit_cast<std::uint32_t>(d) & ok) | (nan & ~ok));
  }
}

using FinishRow = void (*)(const float*, const std::uint8_t*, int, std::size_t, const PixelModel&,
                           float*);

template <bool kNoise, bool kQuantise>
void finish_row_baseline(const float* z, const std::uint8_t* bad, int width,
                         std::size_t first_index, const PixelModel& p, float* out) {
  finish_row<kNoise, kQuantise>(z, bad, width, first_index, p, out);
}

#if defined(__x86_64__) && defined(__GNUC__)
// The noise hash is 64-bit multiplies, which only AVX-512DQ has as vector instructions:
// the same loop compiled for it where the CPU has it (integer arithmetic, and the file
// is built without FP contraction, so the output bits are the same).
template <bool kNoise, bool kQuantise>
[[gnu::target("avx512f,avx512dq,avx512vl,avx512bw")]] void finish_row_avx512(
    const float* z, const std::uint8_t* bad, int width, std::size_t first_index,
    const PixelModel& p, float* out) {
  finish_row<kNoise, kQuantise>(z, bad, width, first_index, p, out);
}
#endif

template <bool kNoise, bool kQuantise>
FinishRow pick_finish_row(bool allow_avx512) {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool has_avx512 =
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
  if (allow_avx512 && has_avx512) return &finish_row_avx512<kNoise, kQuantise>;
#else
  (void)allow_avx512;
#endif
  return &finish_row_baseline<kNoise, kQuantise>;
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
  // The four switches below default to off where imperfections is false (ideal()).
  Sr300Options o =
      p.get_bool("imperfections", true,
                 "false: no noise, quantisation, edge or shadow dropouts (range limits and "
                 "no-return surfaces stay)")
          ? Sr300Options{}
          : ideal();
  o.min_range_m = p.get_double("min_range_m", o.min_range_m,
                               "nearer depth is invalid (the SR300's 150 mm minimum range)");
  o.max_range_m = p.get_double("max_range_m", o.max_range_m, "farther depth is invalid");
  o.noise = p.get_bool("noise", o.noise, "depth noise, sigma growing with depth squared");
  o.noise_sigma_base_m =
      p.get_double("noise_sigma_base_m", o.noise_sigma_base_m, "noise sigma at zero depth");
  o.noise_sigma_quadratic_per_m2 =
      p.get_double("noise_sigma_quadratic_per_m2", o.noise_sigma_quadratic_per_m2,
                   "noise sigma added per square metre of depth (sigma = base + this * z^2)");
  o.depth_unit_m = p.get_double("depth_unit_m", o.depth_unit_m,
                                "depth is rounded to this step; 0: no quantisation");
  o.edge_invalidation = p.get_bool("edge_invalidation", o.edge_invalidation,
                                   "invalidate pixels at depth discontinuities");
  o.edge_threshold_m = p.get_double("edge_threshold_m", o.edge_threshold_m,
                                    "a jump to a neighbour larger than this is a discontinuity");
  o.edge_width_px =
      static_cast<int>(p.get_int("edge_width_px", o.edge_width_px,
                                 "pixels invalidated on each side of a discontinuity (1-16)"));
  o.no_return_cell_px =
      static_cast<int>(p.get_int("no_return_cell_px", o.no_return_cell_px,
                                 "patch size in which a partly black surface loses depth (1-64)"));
  o.projector_shadow = p.get_bool("projector_shadow", o.projector_shadow,
                                  "invalidate what the IR projector does not light");
  o.emitter_baseline_m =
      p.get_double("emitter_baseline_m", o.emitter_baseline_m,
                   "the projector's offset along the image rows, signed (+x: right)");
  o.drop_probability = p.get_double("drop_probability", o.drop_probability,
                                    "chance that a frame is lost (fault tests)");
  o.threads = static_cast<int>(
      p.get_int("model_threads", o.threads, "threads of the SR300 model's pass (1 or 2)"));
  if (o.threads != 1 && o.threads != 2) p.fail("model_threads", "must be 1 or 2");
  o.latency_s =
      p.get_double("latency_s", o.latency_s, "delay before a frame is available (fault tests)");
  if (!(o.min_range_m >= 0.0)) p.fail("min_range_m", "must be >= 0");
  if (!(o.max_range_m > o.min_range_m)) p.fail("max_range_m", "must be above min_range_m");
  if (!(o.noise_sigma_base_m >= 0.0)) p.fail("noise_sigma_base_m", "must be >= 0");
  if (!(o.noise_sigma_quadratic_per_m2 >= 0.0))
    p.fail("noise_sigma_quadratic_per_m2", "must be >= 0");
  if (!(o.depth_unit_m >= 0.0)) p.fail("depth_unit_m", "must be >= 0 (0: no quantisation)");
  if (!(o.edge_threshold_m > 0.0)) p.fail("edge_threshold_m", "must be positive");
  if (o.edge_width_px < 1 || o.edge_width_px > 16) p.fail("edge_width_px", "must be in 1..16");
  if (o.no_return_cell_px < 1 || o.no_return_cell_px > 64)
    p.fail("no_return_cell_px", "must be in 1..64");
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
  // not), then dilated to edge_width_px. Branch-free so that the compiler vectorises it.
  const auto thr = static_cast<float>(o.edge_threshold_m);
  auto edge_row = [&](int v, std::uint8_t* e, std::uint8_t* pair) {
    const float* c = z + at(v, 0);
    mark_edges(c, v > 0 ? c - W : nullptr, v + 1 < H ? c + W : nullptr, W, thr, e, pair);
  };
  const int r = o.edge_width_px - 1;
  // Wider edges need the whole edge map before dilating it; one-pixel edges (the
  // default) are computed row by row below.
  std::vector<std::uint8_t> edge(o.edge_invalidation && r > 0 ? N : 0, 0);
  if (!edge.empty()) {
    parallel_rows([&](int r0, int r1) {
      std::vector<std::uint8_t> pair(static_cast<std::size_t>(W));
      for (int v = r0; v < r1; ++v) edge_row(v, edge.data() + at(v, 0), pair.data());
    });
  }
  const bool shadow = o.projector_shadow && o.emitter_baseline_m != 0.0;
  const double fb = k.fx * o.emitter_baseline_m;
  const bool right = o.emitter_baseline_m > 0.0;
  PixelModel pixel;
  pixel.key = frame_key(seed, frame_index, 0);
  pixel.lo = static_cast<float>(o.min_range_m);
  pixel.hi = static_cast<float>(o.max_range_m);
  pixel.s0 = static_cast<float>(o.noise_sigma_base_m);
  pixel.s2 = static_cast<float>(o.noise_sigma_quadratic_per_m2);
  pixel.unit = static_cast<float>(o.depth_unit_m);
  pixel.inv_unit = pixel.unit > 0.0f ? 1.0f / pixel.unit : 0.0f;
  const bool has_mask = clean.no_return.size() == N;
  const std::uint64_t patch_key = frame_key(seed, frame_index, 1);
  const int cell = std::max(1, o.no_return_cell_px);
  const std::uint64_t cells_per_row = static_cast<std::uint64_t>((W + cell - 1) / cell);
  // Step 2-3's row pass, chosen once per frame.
  const bool quantise = pixel.unit > 0.0f;
  const FinishRow finish = o.noise && quantise ? pick_finish_row<true, true>(o.avx512)
                           : o.noise           ? pick_finish_row<true, false>(o.avx512)
                           : quantise          ? pick_finish_row<false, true>(o.avx512)
                                               : pick_finish_row<false, false>(o.avx512);
  DepthImage out(W, H);

  parallel_rows([&](int r0, int r1) {
    std::vector<std::uint8_t> bad(static_cast<std::size_t>(W)), pair(bad.size());
    for (int v = r0; v < r1; ++v) {
      if (!o.edge_invalidation) {
        std::fill(bad.begin(), bad.end(), 0);
      } else if (r == 0) {
        edge_row(v, bad.data(), pair.data());
      } else {
        for (int u = 0; u < W; ++u) {
          bool any = false;
          for (int dv = std::max(-r, -v); dv <= std::min(r, H - 1 - v) && !any; ++dv)
            for (int du = std::max(-r, -u); du <= std::min(r, W - 1 - u) && !any; ++du)
              any = edge[at(v + dv, u + du)] != 0;
          bad[u] = any;
        }
      }
      const float* zr = z + at(v, 0);
      if (shadow) {
        // Emitter column of each pixel's surface point: u_e = u - fx b / z. Scanning away
        // from the emitter, u_e must keep falling (b > 0) or rising (b < 0); a pixel whose
        // u_e passes the extreme seen so far is behind a surface nearer the emitter.
        double extreme = right ? std::numeric_limits<double>::infinity()
                               : -std::numeric_limits<double>::infinity();
        for (int i = 0; i < W; ++i) {
          const int u = right ? W - 1 - i : i;
          const float d = zr[u];
          if (!std::isfinite(d)) continue;
          const double ue = u - fb / d;
          if (right ? ue > extreme : ue < extreme)
            bad[u] = 1;
          else
            extreme = ue;
        }
      }
      if (has_mask) {
        const std::uint8_t* m = clean.no_return.data() + at(v, 0);
        const std::uint64_t row_key =
            patch_key + static_cast<std::uint64_t>(v / cell) * cells_per_row;
        for (int u = 0; u < W; ++u) {
          if (m[u] == 0) continue;
          // A partial surface's patch drops with probability level / 255.
          const std::uint64_t h = splitmix64(row_key + static_cast<std::uint64_t>(u / cell));
          bad[u] |= static_cast<std::uint8_t>(m[u] == kNoReturnAll || (h >> 8) % 255 < m[u]);
        }
      }
      // 2.-3. Range, no return, noise, quantisation.
      float* dst = out.depth_m.data() + at(v, 0);
      finish(zr, bad.data(), W, at(v, 0), pixel, dst);
    }
  });
  return out;
}

}  // namespace ggtwin::sim
