// The SR300 model's output is part of what makes a generated dataset reproducible: these
// hashes pin its exact bits on a synthetic scene, so a rewrite for speed cannot change a
// single pixel (regenerating the shipped model's dataset must give the same files).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "ggtwin/sim/sr300_model.h"

namespace ggtwin::sim {
namespace {

// 640 x 480: a tilted table at 0.42-0.48 m, boxes (steps), a cylinder-like bump, a
// too-close block, holes, and a no-return patch.
RenderedDepth synthetic_clean() {
  RenderedDepth r;
  r.depth = DepthImage(640, 480);
  r.no_return.assign(640 * 480, 0);
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      float z = 0.42f + 0.06f * static_cast<float>(v) / 480.0f + 0.00001f * static_cast<float>(u);
      if (u > 100 && u < 180 && v > 60 && v < 200) z -= 0.05f;   // box
      if (u > 300 && u < 330 && v > 250 && v < 420) z -= 0.12f;  // tall thin box
      const float du = static_cast<float>(u - 480), dv = static_cast<float>(v - 300);
      if (du * du + dv * dv < 60.0f * 60.0f) z -= 0.03f * (1.0f - (du * du + dv * dv) / 3600.0f);
      if (u > 500 && u < 560 && v > 40 && v < 90) z = 0.12f;  // under the minimum range
      if ((u * 7 + v * 13) % 997 == 0) z = std::numeric_limits<float>::quiet_NaN();  // holes
      if (u > 20 && u < 60 && v > 400 && v < 460)
        r.no_return[static_cast<std::size_t>(v) * 640 + u] = kNoReturnAll;
      r.depth.at(v, u) = z;
    }
  }
  return r;
}

std::uint64_t fnv1a(const DepthImage& d) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const float z : d.depth_m) {
    std::uint32_t bits;
    std::memcpy(&bits, &z, sizeof bits);
    if (std::isnan(z)) bits = 0x7fc00000u;  // one NaN
    for (int b = 0; b < 4; ++b) {
      h ^= (bits >> (8 * b)) & 0xffu;
      h *= 0x100000001b3ull;
    }
  }
  return h;
}

struct GoldenCase {
  const char* name;
  Sr300Options options;
  std::uint64_t hash;
};

Sr300Options with(void (*edit)(Sr300Options&)) {
  Sr300Options o;
  edit(o);
  return o;
}

TEST(Sr300Golden, OutputBitsArePinned) {
  const RenderedDepth clean = synthetic_clean();
  const CameraIntrinsics k = sr300_intrinsics(640, 480);
  const GoldenCase cases[] = {
      {"default", Sr300Options{}, 0x176c25ba216891ccull},
      {"one_thread", with([](Sr300Options& o) { o.threads = 1; }), 0x176c25ba216891ccull},
      {"wide_edges", with([](Sr300Options& o) { o.edge_width_px = 3; }), 0xb0a116a52ffbbb15ull},
      {"emitter_left", with([](Sr300Options& o) { o.emitter_baseline_m = -0.03; }),
       0x915d8053df1a1d80ull},
      {"no_quantisation", with([](Sr300Options& o) { o.depth_unit_m = 0.0; }),
       0xf720a0b2be8ce808ull},
      {"ideal", Sr300Options::ideal(), 0x747922161b9ee21aull},
  };
  for (const GoldenCase& c : cases) {
    for (const bool avx512 : {true, false}) {  // the AVX-512 pass (where the CPU has it) too
      Sr300Options o = c.options;
      o.avx512 = avx512;
      const std::uint64_t h = fnv1a(apply_sr300_model(clean, k, o, 1234, 56));
      EXPECT_EQ(h, c.hash) << c.name << (avx512 ? " (AVX-512 allowed)" : " (baseline)");
    }
  }
}

}  // namespace
}  // namespace ggtwin::sim
