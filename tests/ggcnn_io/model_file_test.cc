#include "ggcnn/model_file.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>

#include "ggcnn/architectures.h"
#include "ggcnn/model_error.h"
#include "io_test_support.h"
#include "support/file_size_limit.h"

namespace {

using ggcnn::Architecture;
using ggcnn::ModelError;
using ggcnn_io_test::message_of;
using ggcnn_io_test::read_bytes;
using ggcnn_io_test::ScratchDir;
using ggcnn_io_test::write_bytes;

// A layout with random weights, and uneven padding so every field is exercised.
ggcnn::NetworkModel random_model(Architecture arch, unsigned seed) {
  ggcnn::NetworkModel m = ggcnn::make_layout(arch);
  m.source = "unit test";
  std::mt19937 rng(seed);
  std::normal_distribution<float> dist(0.0f, 0.1f);
  auto fill = [&](ggcnn::Layer& l) {
    for (float& w : l.weights) w = dist(rng);
    for (float& b : l.bias) b = dist(rng);
  };
  for (auto& l : m.trunk) fill(l);
  for (auto& l : m.heads) fill(l);
  m.trunk[0].pad_bottom = 4;
  m.trunk[0].output_pad_right = 1;
  return m;
}

void expect_same_layer(const ggcnn::Layer& a, const ggcnn::Layer& b) {
  SCOPED_TRACE(a.name);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.in_channels, b.in_channels);
  EXPECT_EQ(a.out_channels, b.out_channels);
  EXPECT_EQ(a.kernel, b.kernel);
  EXPECT_EQ(a.stride, b.stride);
  EXPECT_EQ(a.dilation, b.dilation);
  EXPECT_EQ(a.pad_top, b.pad_top);
  EXPECT_EQ(a.pad_left, b.pad_left);
  EXPECT_EQ(a.pad_bottom, b.pad_bottom);
  EXPECT_EQ(a.pad_right, b.pad_right);
  EXPECT_EQ(a.output_pad_bottom, b.output_pad_bottom);
  EXPECT_EQ(a.output_pad_right, b.output_pad_right);
  EXPECT_EQ(a.pool_size, b.pool_size);
  EXPECT_EQ(a.scale, b.scale);
  EXPECT_EQ(a.relu, b.relu);
  ASSERT_EQ(a.weights.size(), b.weights.size());
  ASSERT_EQ(a.bias.size(), b.bias.size());
  // Bit for bit (memcmp of nothing is not defined for the null data of an empty vector).
  EXPECT_TRUE(a.weights.empty() ||
              std::memcmp(a.weights.data(), b.weights.data(), a.weights.size() * 4) == 0);
  EXPECT_TRUE(a.bias.empty() || std::memcmp(a.bias.data(), b.bias.data(), a.bias.size() * 4) == 0);
}

void expect_same_model(const ggcnn::NetworkModel& a, const ggcnn::NetworkModel& b) {
  EXPECT_EQ(a.architecture, b.architecture);
  EXPECT_EQ(a.input_size, b.input_size);
  ASSERT_EQ(a.trunk.size(), b.trunk.size());
  for (std::size_t i = 0; i < a.trunk.size(); ++i) expect_same_layer(a.trunk[i], b.trunk[i]);
  for (std::size_t i = 0; i < 4; ++i) expect_same_layer(a.heads[i], b.heads[i]);
}

TEST(ModelFile, Crc32MatchesTheStandardCheckValue) {
  EXPECT_EQ(ggcnn::crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(ggcnn::crc32("", 0), 0u);
}

TEST(ModelFile, RoundTripIsBitExactForBothArchitectures) {
  ScratchDir dir;
  for (Architecture arch : {Architecture::ggcnn, Architecture::ggcnn2}) {
    const ggcnn::NetworkModel m = random_model(arch, 7);
    const auto path = dir / (std::string(ggcnn::architecture_name(arch)) + ".ggcnn");
    ggcnn::write_model_file(path, m);
    const ggcnn::NetworkModel back = ggcnn::read_model_file(path, arch);
    expect_same_model(m, back);
    EXPECT_NE(back.source.find("unit test"), std::string::npos) << back.source;
    EXPECT_NE(back.source.find(path.string()), std::string::npos) << back.source;
  }
}

TEST(ModelFile, FileStartsWithMagicVersionAndPayloadLength) {
  ScratchDir dir;
  ggcnn::write_model_file(dir / "m.ggcnn", random_model(Architecture::ggcnn, 1));
  const std::string bytes = read_bytes(dir / "m.ggcnn");
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(0, 8), "GGCNNMDL");
  EXPECT_EQ(bytes.substr(8, 4), std::string("\x01\x00\x00\x00", 4));
  std::uint64_t payload = 0;
  std::memcpy(&payload, bytes.data() + 12, 8);
  EXPECT_EQ(payload + 24, bytes.size());
  // 62,420 parameters are stored as float32.
  EXPECT_GT(bytes.size(), 62420u * 4u);
}

TEST(ModelFile, TruncatedFileIsRefused) {
  ScratchDir dir;
  ggcnn::write_model_file(dir / "m.ggcnn", random_model(Architecture::ggcnn, 2));
  const std::string bytes = read_bytes(dir / "m.ggcnn");
  for (std::size_t keep : {bytes.size() - 1, bytes.size() / 2, std::size_t{30}, std::size_t{10}}) {
    write_bytes(dir / "cut.ggcnn", bytes.substr(0, keep));
    const std::string msg =
        message_of<ModelError>([&] { ggcnn::read_model_file(dir / "cut.ggcnn"); });
    EXPECT_NE(msg.find("truncated model file"), std::string::npos) << keep << ": " << msg;
    EXPECT_NE(msg.find("cut.ggcnn"), std::string::npos) << msg;
  }
}

TEST(ModelFile, FlippedByteIsDetectedByTheChecksum) {
  ScratchDir dir;
  ggcnn::write_model_file(dir / "m.ggcnn", random_model(Architecture::ggcnn2, 3));
  const std::string bytes = read_bytes(dir / "m.ggcnn");
  for (std::size_t at : {std::size_t{30}, bytes.size() / 2, bytes.size() - 2}) {
    std::string bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    write_bytes(dir / "bad.ggcnn", bad);
    const std::string msg =
        message_of<ModelError>([&] { ggcnn::read_model_file(dir / "bad.ggcnn"); });
    EXPECT_NE(msg.find("checksum mismatch"), std::string::npos) << at << ": " << msg;
  }
}

TEST(ModelFile, UnknownMagicIsRefused) {
  ScratchDir dir;
  ggcnn::write_model_file(dir / "m.ggcnn", random_model(Architecture::ggcnn, 4));
  std::string bytes = read_bytes(dir / "m.ggcnn");
  bytes[0] = 'X';
  write_bytes(dir / "bad.ggcnn", bytes);
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::read_model_file(dir / "bad.ggcnn"); });
  EXPECT_NE(msg.find("unknown magic"), std::string::npos) << msg;
}

TEST(ModelFile, UnsupportedVersionIsRefused) {
  ScratchDir dir;
  ggcnn::write_model_file(dir / "m.ggcnn", random_model(Architecture::ggcnn, 5));
  std::string bytes = read_bytes(dir / "m.ggcnn");
  bytes[8] = 2;
  write_bytes(dir / "v2.ggcnn", bytes);
  const std::string msg = message_of<ModelError>([&] { ggcnn::read_model_file(dir / "v2.ggcnn"); });
  EXPECT_NE(msg.find("unsupported .ggcnn format version 2"), std::string::npos) << msg;
}

TEST(ModelFile, WrongArchitectureIsRefused) {
  ScratchDir dir;
  ggcnn::write_model_file(dir / "m.ggcnn", random_model(Architecture::ggcnn2, 6));
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::read_model_file(dir / "m.ggcnn", Architecture::ggcnn); });
  EXPECT_NE(msg.find("holds a ggcnn2 model, but ggcnn was requested"), std::string::npos) << msg;
}

TEST(ModelFile, InconsistentModelIsNotWrittenAndLeavesNoFile) {
  ScratchDir dir;
  ggcnn::NetworkModel m = random_model(Architecture::ggcnn, 8);
  m.trunk[2].weights.pop_back();
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::write_model_file(dir / "m.ggcnn", m); });
  EXPECT_NE(msg.find("layer conv3"), std::string::npos) << msg;
  EXPECT_TRUE(dir.entries().empty());
}

TEST(ModelFile, OverwriteReplacesTheFileAndLeavesNoTemporary) {
  ScratchDir dir;
  ggcnn::write_model_file(dir / "m.ggcnn", random_model(Architecture::ggcnn, 9));
  const ggcnn::NetworkModel second = random_model(Architecture::ggcnn2, 10);
  ggcnn::write_model_file(dir / "m.ggcnn", second);
  expect_same_model(second, ggcnn::read_model_file(dir / "m.ggcnn"));
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"m.ggcnn"}));
}

TEST(ModelFile, AFullDiskIsAModelErrorAndLeavesTheOldFileWhole) {
  ScratchDir dir;
  ggcnn::write_model_file(dir / "m.ggcnn", random_model(Architecture::ggcnn, 11));
  const std::string old_bytes = read_bytes(dir / "m.ggcnn");
  // The file size limit stands in for a full disk: the new model's writes fail midway.
  const int rc = ggtwin_test::run_with_file_size_limit(4096, [&] {
    const std::string msg = message_of<ModelError>(
        [&] { ggcnn::write_model_file(dir / "m.ggcnn", random_model(Architecture::ggcnn2, 12)); });
    return msg.find("cannot write model file") != std::string::npos ? 0 : 3;
  });
  ASSERT_EQ(rc, 0);
  EXPECT_EQ(read_bytes(dir / "m.ggcnn"), old_bytes);
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"m.ggcnn"}));
}

}  // namespace
