// The Keras (RSS2018) and PyTorch (Cornell) GG-CNN imports both run through the float64
// reference forward pass. They are different trainings, so their maps differ; what must
// hold is that both give finite 300x300 maps and read a bar the same way: a horizontal
// bar is grasped across (about +-90 degrees), a vertical one at about 0. A kernel stored
// with kh and kw swapped, or channels mixed up, would break that agreement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "ggcnn/keras_hdf5_import.h"
#include "ggcnn/reference_forward.h"
#include "ggcnn/torch_legacy_import.h"
#include "io_test_support.h"

namespace {

constexpr int kSize = 300;

// A table plane at 0.7 m with a 120 x 24 px bar 5 cm high in the middle, after the
// dougsm/ggcnn pre-processing clip(depth - mean(depth), -1, 1).
std::vector<double> bar_depth(bool vertical) {
  std::vector<double> depth(static_cast<std::size_t>(kSize * kSize), 0.7);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const int along = vertical ? y : x;
      const int across = vertical ? x : y;
      if (std::abs(along - 150) < 60 && std::abs(across - 150) < 12) {
        depth[static_cast<std::size_t>(y * kSize + x)] = 0.65;
      }
    }
  }
  double mean = 0.0;
  for (double d : depth) mean += d;
  mean /= static_cast<double>(depth.size());
  for (double& d : depth) d = std::clamp(d - mean, -1.0, 1.0);
  return depth;
}

void expect_finite_maps(const ggcnn::RawOutputs64& out) {
  EXPECT_EQ(out.size, kSize);
  for (const std::vector<double>* map : {&out.q, &out.cos2phi, &out.sin2phi, &out.width}) {
    ASSERT_EQ(map->size(), static_cast<std::size_t>(kSize * kSize));
    for (double v : *map) ASSERT_TRUE(std::isfinite(v));
  }
}

// Grasp angle in degrees at the best-quality pixel: 0.5 * atan2(sin 2phi, cos 2phi).
double best_angle(const ggcnn::RawOutputs64& out) {
  const auto best =
      static_cast<std::size_t>(std::max_element(out.q.begin(), out.q.end()) - out.q.begin());
  return 0.5 * std::atan2(out.sin2phi[best], out.cos2phi[best]) * 180.0 / std::numbers::pi;
}

// Distance between two grasp angles, which are equivalent modulo 180 degrees.
double angle_distance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

TEST(ImportedModelsForward, KerasAndPyTorchGgcnnGiveFiniteMapsAndAgreeOnBarGraspAngles) {
  GGCNN_IO_REQUIRE_SHARED(h5, "weights/ggcnn_rss2018_keras/epoch_29_model.hdf5");
  GGCNN_IO_REQUIRE_SHARED(pt, "weights/ggcnn_cornell/ggcnn_epoch_23_cornell_statedict.pt");
  const ggcnn::NetworkModel keras = ggcnn::import_keras_hdf5(h5);
  const ggcnn::NetworkModel torch = ggcnn::import_torch_legacy(pt);
  ASSERT_EQ(keras.input_size, kSize);
  ASSERT_EQ(torch.input_size, kSize);

  for (const bool vertical : {false, true}) {
    SCOPED_TRACE(vertical ? "vertical bar" : "horizontal bar");
    const std::vector<double> input = bar_depth(vertical);
    const ggcnn::RawOutputs64 k = ggcnn::reference_forward(keras, input);
    const ggcnn::RawOutputs64 t = ggcnn::reference_forward(torch, input);
    expect_finite_maps(k);
    expect_finite_maps(t);
    const double expected = vertical ? 0.0 : 90.0;  // across the bar
    EXPECT_LT(angle_distance(best_angle(k), expected), 30.0) << best_angle(k);
    EXPECT_LT(angle_distance(best_angle(t), expected), 30.0) << best_angle(t);
  }
}

}  // namespace
