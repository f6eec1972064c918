#include "ggcnn/keras_hdf5_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ggcnn/model_error.h"
#include "io_test_support.h"

namespace {

using ggcnn::Architecture;
using ggcnn::LayerKind;
using ggcnn::ModelError;
using ggcnn_io_test::message_of;
using ggcnn_io_test::ScratchDir;
using ggcnn_io_test::write_bytes;

constexpr const char* kKerasModel = "weights/ggcnn_rss2018_keras/epoch_29_model.hdf5";

// The RSS2018 model_config (Keras 2.0.8): every layer "same"-padded, input 300x300x1.
struct Expected {
  const char* name;
  LayerKind kind;
  int in, out, kernel, stride;
  int pad_before, pad_after;  // TF SAME: conv pads, conv-transpose crops
  bool relu;
};
constexpr Expected kTable[] = {
    {"conv2d_1", LayerKind::conv, 1, 32, 9, 3, 3, 3, true},
    {"conv2d_2", LayerKind::conv, 32, 16, 5, 2, 1, 2, true},
    {"conv2d_3", LayerKind::conv, 16, 8, 3, 2, 0, 1, true},
    {"conv2d_transpose_1", LayerKind::conv_transpose, 8, 8, 3, 2, 0, 1, true},
    {"conv2d_transpose_2", LayerKind::conv_transpose, 8, 16, 5, 2, 1, 2, true},
    {"conv2d_transpose_3", LayerKind::conv_transpose, 16, 32, 9, 3, 3, 3, true},
};
constexpr Expected kHeads[] = {
    {"pos_out", LayerKind::conv, 32, 1, 2, 1, 0, 1, false},
    {"cos_out", LayerKind::conv, 32, 1, 2, 1, 0, 1, false},
    {"sin_out", LayerKind::conv, 32, 1, 2, 1, 0, 1, false},
    {"width_out", LayerKind::conv, 32, 1, 2, 1, 0, 1, false},
};

void expect_layer(const ggcnn::Layer& l, const Expected& e) {
  SCOPED_TRACE(e.name);
  EXPECT_EQ(l.name, e.name);
  EXPECT_EQ(l.kind, e.kind);
  EXPECT_EQ(l.in_channels, e.in);
  EXPECT_EQ(l.out_channels, e.out);
  EXPECT_EQ(l.kernel, e.kernel);
  EXPECT_EQ(l.stride, e.stride);
  EXPECT_EQ(l.dilation, 1);
  EXPECT_EQ(l.pad_top, e.pad_before);
  EXPECT_EQ(l.pad_left, e.pad_before);
  EXPECT_EQ(l.pad_bottom, e.pad_after);
  EXPECT_EQ(l.pad_right, e.pad_after);
  EXPECT_EQ(l.output_pad_bottom, 0);
  EXPECT_EQ(l.output_pad_right, 0);
  EXPECT_EQ(l.relu, e.relu);
  const std::size_t k2 = static_cast<std::size_t>(e.kernel * e.kernel);
  EXPECT_EQ(l.weights.size(), k2 * static_cast<std::size_t>(e.in * e.out));
  EXPECT_EQ(l.bias.size(), static_cast<std::size_t>(e.out));
  bool all_zero = true;
  for (float w : l.weights) {
    EXPECT_TRUE(std::isfinite(w));
    all_zero = all_zero && w == 0.0f;
  }
  EXPECT_FALSE(all_zero);
}

// Output side length of a layer under the Layer semantics documented in network_model.h.
int output_size(const ggcnn::Layer& l, int in) {
  if (l.kind == LayerKind::conv) {
    const int ke = (l.kernel - 1) * l.dilation + 1;
    return (in + l.pad_top + l.pad_bottom - ke) / l.stride + 1;
  }
  return (in - 1) * l.stride + l.dilation * (l.kernel - 1) + 1 - l.pad_top - l.pad_bottom +
         l.output_pad_bottom;
}

TEST(KerasHdf5Import, Rss2018ModelHasTheConfiguredLayerTable) {
  GGCNN_IO_REQUIRE_SHARED(h5, kKerasModel);
  const ggcnn::NetworkModel m = ggcnn::import_keras_hdf5(h5);
  EXPECT_EQ(m.architecture, Architecture::ggcnn);
  EXPECT_EQ(m.input_size, 300);
  ASSERT_EQ(m.trunk.size(), std::size(kTable));
  for (std::size_t i = 0; i < m.trunk.size(); ++i) expect_layer(m.trunk[i], kTable[i]);
  for (std::size_t i = 0; i < 4; ++i) expect_layer(m.heads[i], kHeads[i]);
  EXPECT_NE(m.source.find("Keras 2.0.8"), std::string::npos) << m.source;
}

TEST(KerasHdf5Import, ParameterCountIsTheSumOverTheConfig) {
  GGCNN_IO_REQUIRE_SHARED(h5, kKerasModel);
  std::int64_t expected = 0;
  for (const auto& e : kTable) expected += e.kernel * e.kernel * e.in * e.out + e.out;
  for (const auto& e : kHeads) expected += e.kernel * e.kernel * e.in * e.out + e.out;
  EXPECT_EQ(expected, 62420);  // the same count as the PyTorch GG-CNN
  EXPECT_EQ(ggcnn::import_keras_hdf5(h5).parameter_count(), expected);
}

TEST(KerasHdf5Import, SamePaddingKeepsEverySizeTensorFlowComputed) {
  GGCNN_IO_REQUIRE_SHARED(h5, kKerasModel);
  const ggcnn::NetworkModel m = ggcnn::import_keras_hdf5(h5);
  // TF: ceil(in / s) for SAME conv, in * s for SAME conv-transpose.
  const int sizes[] = {100, 50, 25, 50, 100, 300};
  int size = m.input_size;
  for (std::size_t i = 0; i < m.trunk.size(); ++i) {
    size = output_size(m.trunk[i], size);
    EXPECT_EQ(size, sizes[i]) << m.trunk[i].name;
  }
  for (const auto& head : m.heads) EXPECT_EQ(output_size(head, size), 300) << head.name;
}

TEST(KerasHdf5Import, RequestingGgcnn2IsRefused) {
  GGCNN_IO_REQUIRE_SHARED(h5, kKerasModel);
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::import_keras_hdf5(h5, Architecture::ggcnn2); });
  EXPECT_NE(msg.find("ggcnn2 was requested"), std::string::npos) << msg;
}

TEST(KerasHdf5Import, NonHdf5FileIsRefusedNamingIt) {
  ScratchDir dir;
  write_bytes(dir / "fake.hdf5", "\x89HDF\r\n\x1a\n but nothing more");
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::import_keras_hdf5(dir / "fake.hdf5"); });
  EXPECT_NE(msg.find("fake.hdf5: cannot open as an HDF5 file"), std::string::npos) << msg;
}

}  // namespace
