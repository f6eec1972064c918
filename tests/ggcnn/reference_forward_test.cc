// reference_forward / reference_layer against tiny cases computed independently here.
#include "ggcnn/reference_forward.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "ggcnn/architectures.h"

namespace ggcnn {
namespace {

Layer make_layer(LayerKind kind, int in, int out, int k, int stride, int pad_t, int pad_l,
                 int pad_b, int pad_r) {
  Layer l;
  l.kind = kind;
  l.name = "test";
  l.in_channels = in;
  l.out_channels = out;
  l.kernel = k;
  l.stride = stride;
  l.pad_top = pad_t;
  l.pad_left = pad_l;
  l.pad_bottom = pad_b;
  l.pad_right = pad_r;
  l.weights.assign(weight_count(l), 0.0f);
  l.bias.assign(static_cast<std::size_t>(out), 0.0f);
  return l;
}

Tensor64 random_tensor(int c, int h, int w, unsigned seed) {
  Tensor64 t(c, h, w);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& v : t.data) v = u(rng);
  return t;
}

void randomize(Layer& l, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (float& w : l.weights) w = u(rng);
  for (float& b : l.bias) b = u(rng);
}

TEST(ReferenceForward, SingleChannelConvByHand) {
  // 3x3 input 1..9, 2x2 kernel [[1,2],[3,4]], bias 0.5, no padding, stride 1.
  Layer l = make_layer(LayerKind::conv, 1, 1, 2, 1, 0, 0, 0, 0);
  l.weights = {1, 2, 3, 4};
  l.bias = {0.5f};
  Tensor64 in(1, 3, 3);
  for (int i = 0; i < 9; ++i) in.data[static_cast<std::size_t>(i)] = i + 1;
  const Tensor64 out = reference_layer(l, in);
  ASSERT_EQ(out.height, 2);
  ASSERT_EQ(out.width, 2);
  // 1*1+2*2+4*3+5*4 = 37, 2+6+15+24 = 47, 4+10+21+32 = 67, 5+12+24+36 = 77.
  EXPECT_DOUBLE_EQ(out.at(0, 0, 0), 37.5);
  EXPECT_DOUBLE_EQ(out.at(0, 0, 1), 47.5);
  EXPECT_DOUBLE_EQ(out.at(0, 1, 0), 67.5);
  EXPECT_DOUBLE_EQ(out.at(0, 1, 1), 77.5);
}

TEST(ReferenceForward, ReluClampsNegatives) {
  Layer l = make_layer(LayerKind::conv, 1, 1, 1, 1, 0, 0, 0, 0);
  l.weights = {-1};
  l.relu = true;
  Tensor64 in(1, 1, 2);
  in.data = {2.0, -3.0};
  const Tensor64 out = reference_layer(l, in);
  EXPECT_DOUBLE_EQ(out.at(0, 0, 0), 0.0);
  EXPECT_DOUBLE_EQ(out.at(0, 0, 1), 3.0);
}

// Brute-force conv with asymmetric padding, stride, dilation, two channels each way.
TEST(ReferenceForward, ConvAsymmetricPaddingStrideDilation) {
  for (int dilation : {1, 2}) {
    Layer l = make_layer(LayerKind::conv, 2, 3, 3, 2, 0, 1, 2, 1);
    l.pad_top = 1;
    l.dilation = dilation;
    randomize(l, 7);
    const Tensor64 in = random_tensor(2, 7, 8, 3);
    const Tensor64 out = reference_layer(l, in);
    const int span = dilation * 2 + 1;
    ASSERT_EQ(out.height, (7 + 1 + 2 - span) / 2 + 1);
    ASSERT_EQ(out.width, (8 + 1 + 1 - span) / 2 + 1);
    for (int o = 0; o < 3; ++o) {
      for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
          double acc = l.bias[static_cast<std::size_t>(o)];
          for (int c = 0; c < 2; ++c) {
            for (int ky = 0; ky < 3; ++ky) {
              for (int kx = 0; kx < 3; ++kx) {
                const int iy = 2 * y - 1 + dilation * ky, ix = 2 * x - 1 + dilation * kx;
                if (iy < 0 || iy >= 7 || ix < 0 || ix >= 8) continue;
                acc += l.weights[static_cast<std::size_t>(((o * 2 + c) * 3 + ky) * 3 + kx)] *
                       in.at(c, iy, ix);
              }
            }
          }
          EXPECT_NEAR(out.at(o, y, x), acc, 1e-12) << o << " " << y << " " << x;
        }
      }
    }
  }
}

TEST(ReferenceForward, TransposedConvByHand1D) {
  // 1x2 input [1, 2], kernel row [1, 10, 100] (3x3 kernel with only the middle row), stride 2.
  // Full 1D output (length 5): [1, 10, 100+2, 20, 200]; row 1 of the 3-row full output.
  Layer l = make_layer(LayerKind::conv_transpose, 1, 1, 3, 2, 0, 0, 0, 0);
  l.weights = {0, 0, 0, 1, 10, 100, 0, 0, 0};
  Tensor64 in(1, 1, 2);
  in.data = {1.0, 2.0};
  const Tensor64 out = reference_layer(l, in);
  ASSERT_EQ(out.height, 3);
  ASSERT_EQ(out.width, 5);
  const double row[5] = {1, 10, 102, 20, 200};
  for (int x = 0; x < 5; ++x) {
    EXPECT_DOUBLE_EQ(out.at(0, 0, x), 0.0);
    EXPECT_DOUBLE_EQ(out.at(0, 1, x), row[x]);
    EXPECT_DOUBLE_EQ(out.at(0, 2, x), 0.0);
  }
}

// Gather form: out[o][y][x] = b + sum in[c][iy][ix] w[c][o][ky][kx] over iy*s+ky-pt == y.
TEST(ReferenceForward, TransposedConvStrideAndOutputPadding) {
  struct Case {
    int k, s, pt, pl, pb, pr, opb, opr;
  };
  for (const Case& cs : {Case{3, 2, 1, 1, 1, 1, 1, 1}, Case{5, 2, 2, 2, 2, 2, 1, 1},
                         Case{9, 3, 3, 3, 3, 3, 1, 1}, Case{4, 3, 0, 2, 1, 0, 2, 0}}) {
    Layer l = make_layer(LayerKind::conv_transpose, 2, 3, cs.k, cs.s, cs.pt, cs.pl, cs.pb, cs.pr);
    l.output_pad_bottom = cs.opb;
    l.output_pad_right = cs.opr;
    randomize(l, 11);
    const int h = 4, w = 5;
    const Tensor64 in = random_tensor(2, h, w, 5);
    const Tensor64 out = reference_layer(l, in);
    const int oh = (h - 1) * cs.s - cs.pt - cs.pb + cs.k + cs.opb;
    const int ow = (w - 1) * cs.s - cs.pl - cs.pr + cs.k + cs.opr;
    ASSERT_EQ(out.height, oh);
    ASSERT_EQ(out.width, ow);
    for (int o = 0; o < 3; ++o) {
      for (int y = 0; y < oh; ++y) {
        for (int x = 0; x < ow; ++x) {
          double acc = l.bias[static_cast<std::size_t>(o)];
          for (int c = 0; c < 2; ++c) {
            for (int iy = 0; iy < h; ++iy) {
              for (int ix = 0; ix < w; ++ix) {
                const int ky = y + cs.pt - iy * cs.s, kx = x + cs.pl - ix * cs.s;
                if (ky < 0 || ky >= cs.k || kx < 0 || kx >= cs.k) continue;
                acc += in.at(c, iy, ix) *
                       l.weights[static_cast<std::size_t>(((c * 3 + o) * cs.k + ky) * cs.k + kx)];
              }
            }
          }
          EXPECT_NEAR(out.at(o, y, x), acc, 1e-12) << cs.k << " " << o << " " << y << " " << x;
        }
      }
    }
  }
}

TEST(ReferenceForward, MaxPool) {
  Layer l;
  l.kind = LayerKind::max_pool;
  l.pool_size = 2;
  Tensor64 in(1, 3, 4);  // odd height: last row dropped (floor)
  in.data = {1, 5, 2, 0, 3, -1, 7, 8, 100, 100, 100, 100};
  const Tensor64 out = reference_layer(l, in);
  ASSERT_EQ(out.height, 1);
  ASSERT_EQ(out.width, 2);
  EXPECT_DOUBLE_EQ(out.at(0, 0, 0), 5.0);
  EXPECT_DOUBLE_EQ(out.at(0, 0, 1), 8.0);
}

TEST(ReferenceForward, UpsampleAlignCorners) {
  Layer l;
  l.kind = LayerKind::upsample_bilinear_align_corners;
  l.scale = 2;
  Tensor64 in(1, 2, 2);
  in.data = {0, 3, 6, 9};
  const Tensor64 out = reference_layer(l, in);
  ASSERT_EQ(out.height, 4);
  // Output i samples i * (2-1)/(4-1) = i/3: corners are exact, the rest interpolate.
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      const double expected = 6.0 * y / 3.0 + 3.0 * x / 3.0;
      EXPECT_NEAR(out.at(0, y, x), expected, 1e-12);
    }
  }
  // Non-linear input: check against the formula on a 3x3 -> 6x6 case.
  const Tensor64 in3 = random_tensor(2, 3, 3, 9);
  const Tensor64 out6 = reference_layer(l, in3);
  for (int c = 0; c < 2; ++c) {
    for (int y = 0; y < 6; ++y) {
      for (int x = 0; x < 6; ++x) {
        const double py = y * 2.0 / 5.0, px = x * 2.0 / 5.0;
        const int y0 = static_cast<int>(py), x0 = static_cast<int>(px);
        const int y1 = std::min(y0 + 1, 2), x1 = std::min(x0 + 1, 2);
        const double fy = py - y0, fx = px - x0;
        const double v = (1 - fy) * ((1 - fx) * in3.at(c, y0, x0) + fx * in3.at(c, y0, x1)) +
                         fy * ((1 - fx) * in3.at(c, y1, x0) + fx * in3.at(c, y1, x1));
        EXPECT_NEAR(out6.at(c, y, x), v, 1e-12);
      }
    }
  }
}

TEST(ReferenceForward, HeadsAndOutputSize) {
  // A 1-channel trunk (identity 1x1 conv) and four 1x1 heads with weights 1..4.
  NetworkModel m;
  m.input_size = 3;
  Layer id = make_layer(LayerKind::conv, 1, 1, 1, 1, 0, 0, 0, 0);
  id.weights = {1.0f};
  m.trunk = {id};
  for (int h = 0; h < 4; ++h) {
    Layer head = make_layer(LayerKind::conv, 1, 1, 1, 1, 0, 0, 0, 0);
    head.weights = {static_cast<float>(h + 1)};
    head.bias = {static_cast<float>(-h)};
    m.heads[static_cast<std::size_t>(h)] = head;
  }
  std::vector<double> input(9);
  for (int i = 0; i < 9; ++i) input[static_cast<std::size_t>(i)] = i;
  const RawOutputs64 out = reference_forward(m, input);
  ASSERT_EQ(out.size, 3);
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_DOUBLE_EQ(out.q[i], input[i]);
    EXPECT_DOUBLE_EQ(out.cos2phi[i], 2 * input[i] - 1);
    EXPECT_DOUBLE_EQ(out.sin2phi[i], 3 * input[i] - 2);
    EXPECT_DOUBLE_EQ(out.width[i], 4 * input[i] - 3);
  }
  EXPECT_THROW(reference_forward(m, std::vector<double>(8)), std::invalid_argument);
}

TEST(Architectures, ParameterCounts) {
  EXPECT_EQ(make_ggcnn_layout().parameter_count(), 62420);
  EXPECT_EQ(make_ggcnn2_layout().parameter_count(), 66676);
}

}  // namespace
}  // namespace ggcnn
