// DnnlNetwork (polyphase and native deconvolution) against the float64 reference.
#include "ggcnn/dnnl_network.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ggcnn/architectures.h"
#include "ggcnn/reference_forward.h"
#include "test_models.h"

namespace ggcnn {
namespace {

double max_abs_diff(const std::vector<float>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double m = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    m = std::max(m, std::abs(static_cast<double>(a[i]) - b[i]));
  }
  return m;
}

constexpr DnnlOptions kPolyphase{TransposedConvMode::polyphase, true};
constexpr DnnlOptions kPolyphaseUnfused{TransposedConvMode::polyphase, false};
constexpr DnnlOptions kNative{TransposedConvMode::native, false};

void expect_matches(const NetworkModel& model, const std::vector<float>& input, DnnlOptions options,
                    double tolerance = 1e-4) {
  const RawOutputs64 ref =
      reference_forward(model, std::vector<double>(input.begin(), input.end()));
  DnnlNetwork net(model, options);
  const RawOutputs out = net.forward(input.data(), model.input_size);
  SCOPED_TRACE(options.transposed == TransposedConvMode::polyphase
                   ? (options.fuse_heads ? "polyphase, fused heads" : "polyphase")
                   : "native");
  ASSERT_EQ(out.size, ref.size);
  EXPECT_LT(max_abs_diff(out.q, ref.q), tolerance) << net.describe();
  EXPECT_LT(max_abs_diff(out.cos2phi, ref.cos2phi), tolerance);
  EXPECT_LT(max_abs_diff(out.sin2phi, ref.sin2phi), tolerance);
  EXPECT_LT(max_abs_diff(out.width, ref.width), tolerance);
  // A second call on the same primitives gives the same answer.
  const RawOutputs again = net.forward(input.data(), model.input_size);
  EXPECT_EQ(again.q, out.q);
}

NetworkModel random_model(Architecture a, int input_size, unsigned seed) {
  NetworkModel m = make_layout(a);
  m.input_size = input_size;
  testing::randomize_weights(m, seed);
  return m;
}

TEST(DnnlNetwork, GgcnnRandomWeightsSmallInput) {
  const NetworkModel m = random_model(Architecture::ggcnn, 60, 1);
  const auto input = testing::random_input(60, 2);
  expect_matches(m, input, kPolyphase);
  expect_matches(m, input, kPolyphaseUnfused);
  expect_matches(m, input, kNative);
}

TEST(DnnlNetwork, Ggcnn2RandomWeightsSmallInput) {
  const NetworkModel m = random_model(Architecture::ggcnn2, 48, 3);
  const auto input = testing::random_input(48, 4);
  expect_matches(m, input, kPolyphase);
}

TEST(DnnlNetwork, AsymmetricPadding) {
  NetworkModel m = testing::asymmetric_model();
  testing::randomize_weights(m, 5);
  const auto input = testing::random_input(m.input_size, 6);
  expect_matches(m, input, kPolyphase);
  expect_matches(m, input, kNative);
}

TEST(DnnlNetwork, GgcnnRandomWeightsFullSize) {
  const NetworkModel m = random_model(Architecture::ggcnn, 300, 7);
  expect_matches(m, testing::depth_bump(300), kPolyphase);
}

TEST(DnnlNetwork, RejectsWrongInputSize) {
  const NetworkModel m = random_model(Architecture::ggcnn, 60, 1);
  DnnlNetwork net(m);
  const auto input = testing::random_input(48, 2);
  EXPECT_THROW(net.forward(input.data(), 48), std::invalid_argument);
}

TEST(DnnlNetwork, ProfileListsStages) {
  const NetworkModel m = random_model(Architecture::ggcnn, 60, 1);
  DnnlNetwork net(m);
  net.set_profiling(true);
  const auto input = testing::random_input(60, 2);
  net.forward(input.data(), 60);
  const auto p = net.profile();
  ASSERT_FALSE(p.empty());
  bool interleave = false;
  for (const auto& s : p) {
    EXPECT_EQ(s.calls, 1) << s.name;
    interleave = interleave || s.name.find("interleave") != std::string::npos;
  }
  EXPECT_TRUE(interleave);
}

}  // namespace
}  // namespace ggcnn
