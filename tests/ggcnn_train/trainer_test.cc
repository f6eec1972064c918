#include "ggcnn/train/trainer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ggcnn/model_file.h"
#include "ggcnn/train/torch_network.h"
#include "ggcnn/train/train_loop.h"
#include "ggtwin/dataset/augmentation.h"
#include "ggtwin/dataset/ggtwin_format.h"
#include "ggtwin/error.h"

namespace ggcnn::train {
namespace {

namespace ds = ggtwin::dataset;

// A table at 0.6 m with one box; its grasp across the box's short side.
ds::GgtwinImage box_image(int k) {
  ds::GgtwinImage im;
  im.depth_m = ggtwin::DepthImage(400, 400, 0.6f);
  const int cu = 150 + 40 * k, cv = 220 - 30 * k;
  for (int v = cv - 15; v <= cv + 15; ++v) {
    for (int u = cu - 40; u <= cu + 40; ++u) im.depth_m.at(v, u) = 0.52f;
  }
  im.intrinsics = ggtwin::sr300_intrinsics(400, 400);
  im.grasps.push_back({{double(cu), double(cv), 1.5707, 45.0, 20.0}, true, "lifted"});
  im.grasps.push_back({{double(cu), double(cv), 0.0, 45.0, 20.0}, false, "slipped"});
  return im;
}

std::filesystem::path tiny_dataset(const std::string& name, int n) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("ggcnn_train_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  for (int k = 0; k < n; ++k)
    ds::write_ggtwin_image(dir, static_cast<std::size_t>(k), box_image(k));
  ds::write_ggtwin_manifest(dir, static_cast<std::size_t>(n));
  return dir;
}

std::vector<TrainingExample> examples(const ds::GraspDataset& d) {
  std::vector<TrainingExample> out;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const ds::NetworkView v = ds::make_network_view(d.load(i));
    TrainingExample e;
    e.size = v.size;
    e.input = v.input;
    e.targets = ds::make_grasp_targets(v.positives, v.size);
    out.push_back(std::move(e));
  }
  return out;
}

bool same_weights(const NetworkModel& a, const NetworkModel& b) {
  for (std::size_t i = 0; i < a.trunk.size(); ++i) {
    if (a.trunk[i].weights != b.trunk[i].weights || a.trunk[i].bias != b.trunk[i].bias)
      return false;
  }
  for (std::size_t h = 0; h < 4; ++h) {
    if (a.heads[h].weights != b.heads[h].weights || a.heads[h].bias != b.heads[h].bias)
      return false;
  }
  return true;
}

TEST(Trainer, FiftyStepsReduceTheLoss) {
  const auto dir = tiny_dataset("loss", 2);
  const auto d = ds::open_dataset("ggtwin:" + dir.string());
  const auto ex = examples(*d);
  const std::vector<const TrainingExample*> batch{&ex[0], &ex[1]};
  Trainer t(initial_model(Architecture::ggcnn, 1), 1e-3, 2);
  const double before = t.loss(batch).loss;
  for (int i = 0; i < 50; ++i) t.step(batch);
  const double after = t.loss(batch).loss;
  EXPECT_EQ(t.steps(), 50);
  EXPECT_LT(after, 0.5 * before) << "before " << before << " after " << after;
  std::filesystem::remove_all(dir);
}

TEST(Trainer, InitialisationIsKaimingUniformWithZeroBiases) {
  const NetworkModel m = initial_model(Architecture::ggcnn, 3);
  for (const Layer& l : m.trunk) {
    if (l.weights.empty()) continue;
    const double taps = static_cast<double>(l.kernel) * l.kernel;
    const double fan_in = l.kind == LayerKind::conv ? l.in_channels * taps
                                                    : l.in_channels * taps / (l.stride * l.stride);
    const double bound = std::sqrt(6.0 / fan_in);
    double max_abs = 0.0;
    for (const float w : l.weights) max_abs = std::max(max_abs, std::abs(static_cast<double>(w)));
    EXPECT_LE(max_abs, bound) << l.name;
    EXPECT_GT(max_abs, 0.8 * bound) << l.name;  // spread over the whole range
    for (const float b : l.bias) EXPECT_EQ(b, 0.0f) << l.name;
  }
}

// Mean predicted Q over the pixels whose target is 1.
double q_on_grasp_pixels(const NetworkModel& m, const TrainingExample& e) {
  const TorchNetwork net(m);
  torch::NoGradGuard no_grad;
  std::vector<float> input = e.input;
  const auto x = torch::from_blob(input.data(), {1, 1, e.size, e.size}, torch::kFloat32).clone();
  const torch::Tensor q = net.forward(x).q.reshape({-1});
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < e.targets.q.size(); ++i) {
    if (e.targets.q[i] == 1.0f) sum += q[static_cast<std::int64_t>(i)].item<double>(), ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

TEST(Trainer, GraspPixelWeightMultipliesEachHeadsErrorOnGraspPixels) {
  const auto dir = tiny_dataset("qweight_def", 1);
  const auto d = ds::open_dataset("ggtwin:" + dir.string());
  const auto ex = examples(*d);
  const std::vector<const TrainingExample*> batch{&ex[0]};
  const NetworkModel m = initial_model(Architecture::ggcnn, 4);
  const StepResult plain = Trainer(m, 1e-3, 1, 1.0).loss(batch);
  const StepResult weighted = Trainer(m, 1e-3, 1, 10.0).loss(batch);
  // By hand: mean over pixels of err^2 * (1 + 9 * [Q target = 1]).
  const TorchNetwork net(m);
  torch::NoGradGuard no_grad;
  std::vector<float> input = ex[0].input;
  const auto x = torch::from_blob(input.data(), {1, 1, ex[0].size, ex[0].size}).clone();
  const RawHeads out = net.forward(x);
  const torch::Tensor heads[4] = {out.q, out.cos2phi, out.sin2phi, out.width};
  const std::vector<float>* targets[4] = {&ex[0].targets.q, &ex[0].targets.cos2phi,
                                          &ex[0].targets.sin2phi, &ex[0].targets.width};
  const double got_plain[4] = {plain.q_loss, plain.cos_loss, plain.sin_loss, plain.width_loss};
  const double got[4] = {weighted.q_loss, weighted.cos_loss, weighted.sin_loss,
                         weighted.width_loss};
  for (int h = 0; h < 4; ++h) {
    const torch::Tensor p = heads[h].reshape({-1}).to(torch::kFloat64);
    double sum = 0.0, sum_plain = 0.0;
    for (std::size_t i = 0; i < targets[h]->size(); ++i) {
      const double e = p[static_cast<std::int64_t>(i)].item<double>() - (*targets[h])[i];
      sum_plain += e * e;
      sum += e * e * (ex[0].targets.q[i] == 1.0f ? 10.0 : 1.0);
    }
    const auto n = static_cast<double>(targets[h]->size());
    EXPECT_NEAR(got_plain[h], sum_plain / n, 1e-5 * sum_plain / n + 1e-9) << "head " << h;
    EXPECT_NEAR(got[h], sum / n, 1e-5 * sum / n + 1e-9) << "head " << h;
    EXPECT_GT(got[h], got_plain[h]) << "head " << h;  // the box's grasp pixels count
  }
  EXPECT_THROW(Trainer(m, 1e-3, 1, 0.0), ggtwin::InputError);
  std::filesystem::remove_all(dir);
}

TEST(Trainer, GraspPixelWeightRaisesQOnGraspPixels) {
  const auto dir = tiny_dataset("qweight", 2);
  const auto d = ds::open_dataset("ggtwin:" + dir.string());
  const auto ex = examples(*d);
  const std::vector<const TrainingExample*> batch{&ex[0], &ex[1]};
  auto q_after = [&](double weight) {
    Trainer t(initial_model(Architecture::ggcnn, 1), 1e-3, 2, weight);
    for (int i = 0; i < 40; ++i) t.step(batch);
    return q_on_grasp_pixels(t.model(), ex[0]);
  };
  // Deterministic (fixed seed and threads): without the weight both runs are identical.
  const double plain = q_after(1.0), weighted = q_after(10.0);
  EXPECT_GT(weighted, plain) << "plain " << plain << " weighted " << weighted;
  std::filesystem::remove_all(dir);
}

TEST(Trainer, SameSeedGivesBitwiseIdenticalWeights) {
  const auto dir = tiny_dataset("seed", 2);
  const auto d = ds::open_dataset("ggtwin:" + dir.string());
  const auto ex = examples(*d);
  const std::vector<const TrainingExample*> batch{&ex[0], &ex[1]};
  auto run = [&](std::uint64_t seed) {
    Trainer t(initial_model(Architecture::ggcnn, seed), 1e-3, 2);
    for (int i = 0; i < 3; ++i) t.step(batch);
    return t.model();
  };
  const NetworkModel a = run(5), b = run(5), c = run(6);
  EXPECT_TRUE(same_weights(a, b));
  EXPECT_FALSE(same_weights(a, c));
  std::filesystem::remove_all(dir);
}

TEST(TrainLoop, CheckpointsResumeToTheSameWeights) {
  const auto dir = tiny_dataset("resume", 3);
  const auto d = ds::open_dataset("ggtwin:" + dir.string());
  TrainOptions o;
  o.epochs = 2;
  o.batch_size = 2;
  o.seed = 9;
  o.progress = false;
  o.out_dir = dir / "full";
  const std::vector<std::size_t> train{0, 1}, val{2};
  const auto full = train_ggcnn(*d, train, d.get(), val, o);
  ASSERT_EQ(full.size(), 2u);
  EXPECT_EQ(full[1].val_total, 1);
  EXPECT_TRUE(std::filesystem::exists(o.out_dir / "best.ggcnn"));
  EXPECT_TRUE(std::filesystem::exists(o.out_dir / "training_log.json"));

  TrainOptions first = o;
  first.epochs = 1;
  first.out_dir = dir / "split";
  train_ggcnn(*d, train, d.get(), val, first);
  TrainOptions second = o;
  second.out_dir = dir / "split";
  second.resume = checkpoint_model_path(dir / "split", 1);
  const auto resumed = train_ggcnn(*d, train, d.get(), val, second);
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_EQ(resumed[0].epoch, 2);
  EXPECT_TRUE(same_weights(read_model_file(checkpoint_model_path(dir / "full", 2)),
                           read_model_file(checkpoint_model_path(dir / "split", 2))));

  TrainOptions bad = o;
  bad.resume = dir / "missing.ggcnn";
  EXPECT_THROW(train_ggcnn(*d, train, nullptr, {}, bad), ggtwin::InputError);
  bad = o;
  bad.batch_size = 0;
  EXPECT_THROW(train_ggcnn(*d, train, nullptr, {}, bad), ggtwin::InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ggcnn::train
