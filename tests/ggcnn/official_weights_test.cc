// The official Cornell weights (shared data, .npy per tensor): DnnlNetwork's raw outputs
// equal the float64 reference within 1e-4 on a synthetic depth bump.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ggcnn/architectures.h"
#include "ggcnn/dnnl_network.h"
#include "ggcnn/reference_forward.h"
#include "ggtwin/npy.h"
#include "ggtwin/shared_data.h"
#include "support/skip_in_ci.h"
#include "test_models.h"

namespace ggcnn {
namespace {

void load_npy_dir(NetworkModel& m, const std::filesystem::path& dir) {
  auto load = [&dir](Layer& l) {
    const ggtwin::NpyArray w = ggtwin::read_npy(dir / (l.name + ".weight.npy"));
    const ggtwin::NpyArray b = ggtwin::read_npy(dir / (l.name + ".bias.npy"));
    ASSERT_EQ(w.data.size(), l.weights.size()) << l.name;
    ASSERT_EQ(b.data.size(), l.bias.size()) << l.name;
    l.weights = w.data;
    l.bias = b.data;
  };
  for (Layer& l : m.trunk) {
    if (!l.weights.empty()) load(l);
  }
  for (Layer& l : m.heads) load(l);
}

double max_abs_diff(const std::vector<float>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    m = std::max(m, std::abs(static_cast<double>(a[i]) - b[i]));
  }
  return m;
}

void check_official(Architecture a) {
  const std::string rel = std::string("weights/") + architecture_name(a) + "_cornell/npy";
  const auto dir = ggtwin::find_shared_data(rel);
  if (!dir)
    GGTWIN_SKIP_MISSING_DATA("shared data " << rel << " not found (set GGTWIN_SHARED_DATA)");
  NetworkModel m = make_layout(a);
  load_npy_dir(m, *dir);
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_EQ(m.parameter_count(), a == Architecture::ggcnn ? 62420 : 66676);

  const std::vector<float> input = testing::depth_bump(300);
  const RawOutputs64 ref = reference_forward(m, std::vector<double>(input.begin(), input.end()));
  DnnlNetwork net(m);
  const RawOutputs out = net.forward(input.data(), 300);
  ASSERT_EQ(out.size, 300);
  ASSERT_EQ(ref.size, 300);
  const double dq = max_abs_diff(out.q, ref.q), dc = max_abs_diff(out.cos2phi, ref.cos2phi),
               ds = max_abs_diff(out.sin2phi, ref.sin2phi), dw = max_abs_diff(out.width, ref.width);
  EXPECT_LT(dq, 1e-4);
  EXPECT_LT(dc, 1e-4);
  EXPECT_LT(ds, 1e-4);
  EXPECT_LT(dw, 1e-4);
  // The outputs are not trivially zero: the bump gives a q response.
  double q_range = 0.0;
  for (double v : ref.q) q_range = std::max(q_range, std::abs(v));
  EXPECT_GT(q_range, 1e-3);
  std::printf("%s: max |dnnl - float64| q %.2g cos %.2g sin %.2g width %.2g; max |q| %.3g\n",
              architecture_name(a), dq, dc, ds, dw, q_range);
}

TEST(OfficialWeights, GgcnnMatchesReference) { check_official(Architecture::ggcnn); }
TEST(OfficialWeights, Ggcnn2MatchesReference) { check_official(Architecture::ggcnn2); }

}  // namespace
}  // namespace ggcnn
