// The polyphase rewrite of a transposed conv, checked in float64 against the direct form.
#include "ggcnn/polyphase_transpose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ggcnn/architectures.h"

namespace ggcnn {
namespace {

Layer random_transposed(int in, int out, int k, int s, int pt, int pl, int pb, int pr, int opb,
                        int opr, unsigned seed) {
  Layer l;
  l.kind = LayerKind::conv_transpose;
  l.name = "t";
  l.in_channels = in;
  l.out_channels = out;
  l.kernel = k;
  l.stride = s;
  l.pad_top = pt;
  l.pad_left = pl;
  l.pad_bottom = pb;
  l.pad_right = pr;
  l.output_pad_bottom = opb;
  l.output_pad_right = opr;
  l.relu = true;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  l.weights.resize(weight_count(l));
  for (float& w : l.weights) w = u(rng);
  l.bias.resize(static_cast<std::size_t>(out));
  for (float& b : l.bias) b = u(rng);
  return l;
}

TEST(PolyphaseTranspose, MatchesDirectTransposedConv) {
  struct Case {
    int k, s, pt, pl, pb, pr, opb, opr, h, w;
  };
  for (const Case& c : {Case{3, 2, 1, 1, 1, 1, 1, 1, 5, 6}, Case{5, 2, 2, 2, 2, 2, 1, 1, 4, 4},
                        Case{9, 3, 3, 3, 3, 3, 1, 1, 5, 4}, Case{4, 3, 0, 2, 1, 0, 2, 0, 3, 5},
                        Case{2, 2, 0, 0, 0, 0, 0, 0, 3, 3}, Case{3, 1, 1, 0, 1, 2, 0, 0, 4, 5},
                        Case{7, 3, 4, 5, 2, 1, 0, 2, 4, 4}}) {
    const Layer t = random_transposed(3, 2, c.k, c.s, c.pt, c.pl, c.pb, c.pr, c.opb, c.opr, 17);
    const auto r = make_polyphase_rewrite(t, c.h, c.w);
    ASSERT_TRUE(r.has_value()) << "k" << c.k << " s" << c.s;
    Tensor64 in(3, c.h, c.w);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (double& v : in.data) v = u(rng);
    const Tensor64 direct = reference_layer(t, in);
    const Tensor64 phases = reference_layer(r->conv, in);
    ASSERT_EQ(phases.height, r->y.count);
    ASSERT_EQ(phases.width, r->x.count);
    const Tensor64 poly = interleave_phases(*r, phases);
    ASSERT_EQ(poly.height, direct.height);
    ASSERT_EQ(poly.width, direct.width);
    for (std::size_t i = 0; i < direct.data.size(); ++i) {
      ASSERT_NEAR(poly.data[i], direct.data[i], 1e-12) << "k" << c.k << " s" << c.s << " i" << i;
    }
  }
}

TEST(PolyphaseTranspose, GgcnnLayerShapes) {
  const NetworkModel m = make_ggcnn_layout();
  const auto r = make_polyphase_rewrite(m.trunk[5], 100, 100);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->conv.in_channels, 16);
  EXPECT_EQ(r->conv.out_channels, 288);
  EXPECT_EQ(r->conv.kernel, 3);
  EXPECT_EQ(r->y.output_size, 301);
}

TEST(PolyphaseTranspose, RejectsDilation) {
  Layer t = random_transposed(1, 1, 3, 2, 0, 0, 0, 0, 0, 0, 1);
  t.dilation = 2;
  EXPECT_FALSE(make_polyphase_rewrite(t, 4, 4).has_value());
}

}  // namespace
}  // namespace ggcnn
