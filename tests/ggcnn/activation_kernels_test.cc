// The float phase interleave and align-corners upsampling in every supported layout,
// against their float64 counterparts.
#include <gtest/gtest.h>

#include <random>

#include "ggcnn/activation_layout.h"
#include "ggcnn/phase_interleave.h"
#include "ggcnn/polyphase_transpose.h"
#include "ggcnn/reference_forward.h"
#include "ggcnn/upsample_align_corners.h"
#include "test_models.h"

namespace ggcnn {
namespace {

std::vector<float> pack(const Tensor64& t, const ActivationLayout& l) {
  std::vector<float> v(l.size(), 0.0f);
  for (int c = 0; c < t.channels; ++c) {
    for (int y = 0; y < t.height; ++y) {
      for (int x = 0; x < t.width; ++x) v[l.offset(c, y, x)] = static_cast<float>(t.at(c, y, x));
    }
  }
  return v;
}

Tensor64 random_tensor(int c, int h, int w, unsigned seed) {
  Tensor64 t(c, h, w);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (double& v : t.data) v = u(rng);  // float-representable values
  return t;
}

TEST(PhaseInterleave, AllLayoutPairs) {
  for (int channels : {16, 8, 3}) {
    const Layer t = testing::layer(LayerKind::conv_transpose, 2, channels, 5, 2, 2, 1, 1, 1);
    const auto r = make_polyphase_rewrite(t, 5, 5);
    ASSERT_TRUE(r.has_value());
    const Tensor64 phases = random_tensor(r->conv.out_channels, r->y.count, r->x.count, 3);
    const Tensor64 expected = interleave_phases(*r, phases);
    for (int pb : {1, 8, 16, 0}) {
      for (int ob : {1, 8, 16, 0}) {
        const ActivationLayout pl{phases.channels, phases.height, phases.width,
                                  pb == 0 ? phases.channels : pb};
        const ActivationLayout ol{expected.channels, expected.height, expected.width,
                                  ob == 0 ? expected.channels : ob};
        const std::vector<float> p = pack(phases, pl);
        std::vector<float> out(ol.size(), -7.0f);
        interleave_phases(*r, p.data(), pl, out.data(), ol);
        for (int c = 0; c < expected.channels; ++c) {
          for (int y = 0; y < expected.height; ++y) {
            for (int x = 0; x < expected.width; ++x) {
              ASSERT_EQ(out[ol.offset(c, y, x)], static_cast<float>(expected.at(c, y, x)))
                  << "C " << channels << " blocks " << pb << "->" << ob << " run "
                  << interleave_run_length(*r, pl, ol);
            }
          }
        }
      }
    }
  }
}

TEST(UpsampleAlignCorners, MatchesReferenceInEveryBlock) {
  Layer up;
  up.kind = LayerKind::upsample_bilinear_align_corners;
  up.scale = 2;
  for (int channels : {16, 5}) {
    const Tensor64 in = random_tensor(channels, 7, 6, 9);
    const Tensor64 expected = reference_layer(up, in);
    for (int block : {1, 8, 16, 0}) {
      const int b = block == 0 ? channels : block;
      const ActivationLayout il{channels, 7, 6, b}, ol{channels, 14, 12, b};
      const std::vector<float> packed = pack(in, il);
      std::vector<float> out(ol.size(), 0.0f);
      UpsampleAlignCorners(il, ol).run(packed.data(), out.data());
      for (int c = 0; c < channels; ++c) {
        for (int y = 0; y < 14; ++y) {
          for (int x = 0; x < 12; ++x) {
            ASSERT_NEAR(out[ol.offset(c, y, x)], expected.at(c, y, x), 1e-6)
                << "block " << b << " c " << c << " y " << y << " x " << x;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace ggcnn
