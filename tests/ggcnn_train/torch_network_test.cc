#include "ggcnn/train/torch_network.h"

#include <gtest/gtest.h>

#include "ggcnn/architectures.h"
#include "ggcnn/reference_forward.h"
#include "ggcnn/train/trainer.h"

namespace ggcnn::train {
namespace {

// Max |a - b| over two tensors.
double max_diff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>();
}

class PolyphaseTransposeTest : public ::testing::TestWithParam<int> {};

// Each of GG-CNN's transposed convolutions (convt1..3), at the size it sees in the network.
TEST_P(PolyphaseTransposeTest, MatchesConvTranspose2dInForwardAndGradient) {
  torch::manual_seed(3);
  const NetworkModel m = make_ggcnn_layout();
  const Layer& l = m.trunk[static_cast<std::size_t>(GetParam())];
  ASSERT_EQ(l.kind, LayerKind::conv_transpose);
  const int in_size[] = {0, 0, 0, 25, 50, 100};
  const int s = in_size[GetParam()];
  const auto x = torch::randn({2, l.in_channels, s, s}).set_requires_grad(true);
  const auto w = (torch::randn({l.in_channels, l.out_channels, l.kernel, l.kernel}) * 0.1)
                     .set_requires_grad(true);
  const auto b = torch::randn({l.out_channels}).set_requires_grad(true);
  const auto go = torch::randn_like(native_conv_transpose2d(x, w, b, l));

  const auto y_ref = native_conv_transpose2d(x, w, b, l);
  const auto grads_ref = torch::autograd::grad({y_ref}, {x, w, b}, {go});
  const auto y = polyphase_conv_transpose2d(x, w, b, l);
  ASSERT_EQ(y.sizes(), y_ref.sizes());
  const auto grads = torch::autograd::grad({y}, {x, w, b}, {go});

  EXPECT_LT(max_diff(y, y_ref), 1e-4);
  EXPECT_LT(max_diff(grads[0], grads_ref[0]), 1e-3);    // d/dx
  EXPECT_LT(max_diff(grads[1], grads_ref[1]), 1e-2);    // d/dweight: sums over 2 x s^2 terms
  EXPECT_LT(max_diff(grads[2], grads_ref[2]), 1e-2);    // d/dbias
  EXPECT_GT(grads[1].abs().max().item<double>(), 1.0);  // the gradient is not trivially zero
}

INSTANTIATE_TEST_SUITE_P(GgcnnLayers, PolyphaseTransposeTest, ::testing::Values(3, 4, 5));

class ConversionTest : public ::testing::TestWithParam<Architecture> {};

TEST_P(ConversionTest, ForwardMatchesReferenceForwardAndWeightsRoundTrip) {
  const NetworkModel model = initial_model(GetParam(), 11);
  const TorchNetwork net(model);
  const NetworkModel back = net.to_model();
  for (std::size_t i = 0; i < model.trunk.size(); ++i) {
    EXPECT_EQ(back.trunk[i].weights, model.trunk[i].weights) << model.trunk[i].name;
    EXPECT_EQ(back.trunk[i].bias, model.trunk[i].bias) << model.trunk[i].name;
  }
  for (std::size_t h = 0; h < 4; ++h) EXPECT_EQ(back.heads[h].weights, model.heads[h].weights);

  const int s = model.input_size;
  std::vector<double> input(static_cast<std::size_t>(s) * s);
  for (std::size_t i = 0; i < input.size(); ++i) {
    input[i] = 0.3 * std::sin(0.013 * static_cast<double>(i)) + 0.1 * std::cos(0.07 * i);
  }
  const RawOutputs64 ref = reference_forward(model, input);
  torch::NoGradGuard no_grad;
  const auto x = torch::tensor(input, torch::kFloat64).to(torch::kFloat32).reshape({1, 1, s, s});
  const RawHeads out = net.forward(x);
  const std::vector<double>* ref_heads[4] = {&ref.q, &ref.cos2phi, &ref.sin2phi, &ref.width};
  const torch::Tensor heads[4] = {out.q, out.cos2phi, out.sin2phi, out.width};
  for (int h = 0; h < 4; ++h) {
    const auto r = torch::tensor(*ref_heads[h], torch::kFloat64).reshape({1, 1, s, s});
    EXPECT_LT(max_diff(heads[h].to(torch::kFloat64), r), 1e-5) << "head " << h;
    EXPECT_GT(r.abs().max().item<double>(), 1e-3);  // a non-trivial output
  }
}

INSTANTIATE_TEST_SUITE_P(Architectures, ConversionTest,
                         ::testing::Values(Architecture::ggcnn, Architecture::ggcnn2),
                         [](const ::testing::TestParamInfo<Architecture>& param_info) {
                           return std::string(architecture_name(param_info.param));
                         });

}  // namespace
}  // namespace ggcnn::train
