#include "ggcnn/torch_legacy_import.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ggcnn/architectures.h"
#include "ggcnn/model_error.h"
#include "ggcnn/state_dict.h"
#include "ggtwin/npy.h"
#include "io_test_support.h"

namespace {

using ggcnn::Architecture;
using ggcnn::ModelError;
using ggcnn_io_test::message_of;
using ggcnn_io_test::read_bytes;
using ggcnn_io_test::ScratchDir;
using ggcnn_io_test::write_bytes;

constexpr const char* kGgcnnPt = "weights/ggcnn_cornell/ggcnn_epoch_23_cornell_statedict.pt";
constexpr const char* kGgcnn2Pt = "weights/ggcnn2_cornell/epoch_50_cornell_statedict.pt";

// INDEX.tsv rows: tensor name, dtype, shape "[a, b]".
struct IndexRow {
  std::string name;
  std::vector<std::int64_t> shape;
};

std::vector<IndexRow> read_index(const std::filesystem::path& tsv) {
  std::ifstream in(tsv);
  std::vector<IndexRow> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    IndexRow row;
    std::string dtype;
    std::string shape;
    std::getline(fields, row.name, '\t');
    std::getline(fields, dtype, '\t');
    std::getline(fields, shape);
    for (char& c : shape) {
      if (c == '[' || c == ']' || c == ',') c = ' ';
    }
    std::istringstream dims(shape);
    for (std::int64_t d; dims >> d;) row.shape.push_back(d);
    rows.push_back(row);
  }
  return rows;
}

// Every tensor of the .pt equals its .npy copy bit for bit, in INDEX.tsv's order.
void expect_matches_npy_copies(const std::vector<ggcnn::StateDictTensor>& tensors,
                               const std::filesystem::path& npy_dir) {
  const std::vector<IndexRow> index = read_index(npy_dir / "INDEX.tsv");
  ASSERT_EQ(tensors.size(), index.size());
  for (std::size_t i = 0; i < index.size(); ++i) {
    SCOPED_TRACE(index[i].name);
    EXPECT_EQ(tensors[i].name, index[i].name);
    EXPECT_EQ(tensors[i].shape, index[i].shape);
    const ggtwin::NpyArray npy = ggtwin::read_npy(npy_dir / (index[i].name + ".npy"));
    EXPECT_EQ(npy.shape, index[i].shape);
    ASSERT_EQ(tensors[i].data.size(), npy.data.size());
    EXPECT_EQ(std::memcmp(tensors[i].data.data(), npy.data.data(), npy.data.size() * 4), 0);
  }
}

// The model's layers hold exactly the state_dict's tensors.
void expect_model_holds(const ggcnn::NetworkModel& model,
                        const std::vector<ggcnn::StateDictTensor>& tensors) {
  std::map<std::string, const std::vector<float>*> by_name;
  for (const auto& t : tensors) by_name[t.name] = &t.data;
  std::size_t seen = 0;
  auto check = [&](const ggcnn::Layer& l) {
    if (l.weights.empty()) return;
    ASSERT_TRUE(by_name.count(l.name + ".weight")) << l.name;
    EXPECT_EQ(l.weights, *by_name[l.name + ".weight"]) << l.name;
    EXPECT_EQ(l.bias, *by_name[l.name + ".bias"]) << l.name;
    seen += 2;
  };
  for (const auto& l : model.trunk) check(l);
  for (const auto& l : model.heads) check(l);
  EXPECT_EQ(seen, tensors.size());
}

TEST(TorchLegacyImport, GgcnnCornellWeightsEqualTheNpyCopiesBitForBit) {
  GGCNN_IO_REQUIRE_SHARED(pt, kGgcnnPt);
  GGCNN_IO_REQUIRE_SHARED(npy, "weights/ggcnn_cornell/npy");
  const auto tensors = ggcnn::read_torch_legacy_state_dict(pt);
  expect_matches_npy_copies(tensors, npy);
  const ggcnn::NetworkModel model = ggcnn::import_torch_legacy(pt);
  EXPECT_EQ(model.architecture, Architecture::ggcnn);
  EXPECT_EQ(model.parameter_count(), 62420);
  expect_model_holds(model, tensors);
}

TEST(TorchLegacyImport, Ggcnn2CornellWeightsEqualTheNpyCopiesBitForBit) {
  GGCNN_IO_REQUIRE_SHARED(pt, kGgcnn2Pt);
  GGCNN_IO_REQUIRE_SHARED(npy, "weights/ggcnn2_cornell/npy");
  const auto tensors = ggcnn::read_torch_legacy_state_dict(pt);
  expect_matches_npy_copies(tensors, npy);
  const ggcnn::NetworkModel model = ggcnn::import_torch_legacy(pt, Architecture::ggcnn2);
  EXPECT_EQ(model.architecture, Architecture::ggcnn2);
  EXPECT_EQ(model.parameter_count(), 66676);
  expect_model_holds(model, tensors);
}

TEST(TorchLegacyImport, RequestingTheOtherArchitectureIsRefused) {
  GGCNN_IO_REQUIRE_SHARED(pt, kGgcnn2Pt);
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::import_torch_legacy(pt, Architecture::ggcnn); });
  EXPECT_NE(msg.find("holds ggcnn2 weights, but ggcnn was requested"), std::string::npos) << msg;
}

TEST(TorchLegacyImport, TruncatedFileIsRefused) {
  GGCNN_IO_REQUIRE_SHARED(pt, kGgcnnPt);
  ScratchDir dir;
  const std::string bytes = read_bytes(pt);
  write_bytes(dir / "cut_data.pt", bytes.substr(0, bytes.size() - 100));
  write_bytes(dir / "cut_pickle.pt", bytes.substr(0, 1000));
  for (const char* name : {"cut_data.pt", "cut_pickle.pt"}) {
    const std::string msg =
        message_of<ModelError>([&] { ggcnn::read_torch_legacy_state_dict(dir / name); });
    EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
    EXPECT_NE(msg.find(name), std::string::npos) << msg;
  }
}

// --- synthetic legacy files -------------------------------------------------------------

// Emits the pickle opcodes torch.save (legacy) uses, to craft small test files.
class LegacyWriter {
 public:
  struct Tensor {
    std::string name, key;
    std::int64_t offset = 0;
    std::vector<std::int64_t> size, stride;
  };
  struct Storage {
    std::string key;
    std::vector<float> data;
    std::string type = "FloatStorage";
  };

  static std::string file(const std::vector<Tensor>& tensors, const std::vector<Storage>& storages,
                          const std::string& extra_global = {}) {
    std::string s;
    s += "\x80\x02\x8a\x0a";
    s += std::string("\x6c\xfc\x9c\x46\xf9\x20\x6a\xa8\x50\x19", 10) + ".";
    s += "\x80\x02M\xe9\x03.";
    s += "\x80\x02}(" + str("little_endian") + "\x88u.";
    s += "\x80\x02" + global("collections", "OrderedDict") + ")R(";
    for (const Tensor& t : tensors) {
      const Storage* st = nullptr;
      for (const auto& candidate : storages) {
        if (candidate.key == t.key) st = &candidate;
      }
      s += str(t.name) + global("torch._utils", "_rebuild_tensor_v2") + "(";
      s += "(" + str("storage") + global("torch", st ? st->type : "FloatStorage") + str(t.key) +
           str("cpu") + integer(st ? static_cast<std::int64_t>(st->data.size()) : 0) + "Nt";
      s += "Q" + integer(t.offset) + tuple(t.size) + tuple(t.stride) + "\x89";
      s += global("collections", "OrderedDict") + ")Rt";
      s += "R";
    }
    if (!extra_global.empty()) {  // "name" is os.name; "module.name" names its module
      const auto dot = extra_global.rfind('.');
      const std::string module = dot == std::string::npos ? "os" : extra_global.substr(0, dot);
      s += str("x") + global(module, extra_global.substr(dot + 1)) + ")R";
    }
    s += "u.";
    s += "\x80\x02](";
    for (const Storage& st : storages) s += str(st.key);
    s += "e.";
    for (const Storage& st : storages) {
      const std::uint64_t n = st.data.size();
      s += std::string(reinterpret_cast<const char*>(&n), 8);
      s += std::string(reinterpret_cast<const char*>(st.data.data()), st.data.size() * 4);
    }
    return s;
  }

 private:
  static std::string u32(std::uint32_t v) {
    return std::string(reinterpret_cast<const char*>(&v), 4);
  }
  static std::string str(const std::string& v) {
    return "X" + u32(static_cast<std::uint32_t>(v.size())) + v;
  }
  static std::string integer(std::int64_t v) { return "J" + u32(static_cast<std::uint32_t>(v)); }
  static std::string global(const std::string& module, const std::string& name) {
    return "c" + module + "\n" + name + "\n";
  }
  static std::string tuple(const std::vector<std::int64_t>& v) {
    std::string s = "(";
    for (std::int64_t x : v) s += integer(x);
    return s + "t";
  }
};

TEST(TorchLegacyImport, SyntheticFileWithSharedStorageAndOffsetReadsTheRightSlices) {
  ScratchDir dir;
  const std::vector<float> values = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  write_bytes(dir / "s.pt",
              LegacyWriter::file({{"a", "k1", 0, {2, 3}, {3, 1}}, {"b", "k1", 6, {4}, {1}}},
                                 {{"k1", values}}));
  const auto tensors = ggcnn::read_torch_legacy_state_dict(dir / "s.pt");
  ASSERT_EQ(tensors.size(), 2u);
  EXPECT_EQ(tensors[0].name, "a");
  EXPECT_EQ(tensors[0].shape, (std::vector<std::int64_t>{2, 3}));
  EXPECT_EQ(tensors[0].data, (std::vector<float>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(tensors[1].data, (std::vector<float>{6, 7, 8, 9}));
}

TEST(TorchLegacyImport, NonContiguousTensorIsRefused) {
  ScratchDir dir;
  write_bytes(dir / "t.pt", LegacyWriter::file({{"w", "k", 0, {2, 3}, {1, 2}}},
                                               {{"k", std::vector<float>(6, 1.0f)}}));
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::read_torch_legacy_state_dict(dir / "t.pt"); });
  EXPECT_NE(msg.find("tensor w is not contiguous"), std::string::npos) << msg;
}

TEST(TorchLegacyImport, TensorOutsideItsStorageIsRefused) {
  ScratchDir dir;
  write_bytes(dir / "t.pt",
              LegacyWriter::file({{"w", "k", 4, {3}, {1}}}, {{"k", std::vector<float>(6, 1.0f)}}));
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::read_torch_legacy_state_dict(dir / "t.pt"); });
  EXPECT_NE(msg.find("lies outside its storage"), std::string::npos) << msg;
}

TEST(TorchLegacyImport, UnsupportedStorageTypeIsRefused) {
  ScratchDir dir;
  LegacyWriter::Storage half{"k", std::vector<float>(2, 0.0f), "HalfStorage"};
  write_bytes(dir / "t.pt", LegacyWriter::file({{"w", "k", 0, {2}, {1}}}, {half}));
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::read_torch_legacy_state_dict(dir / "t.pt"); });
  EXPECT_NE(msg.find("unsupported type torch.HalfStorage"), std::string::npos) << msg;
}

TEST(TorchLegacyImport, UnknownPythonGlobalIsRefusedByName) {
  ScratchDir dir;
  write_bytes(dir / "t.pt", LegacyWriter::file({}, {}, "system"));
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::read_torch_legacy_state_dict(dir / "t.pt"); });
  EXPECT_NE(msg.find("unsupported Python global os.system"), std::string::npos) << msg;
  for (const char* name : {"builtins.eval", "builtins.exec", "subprocess.Popen", "posix.system"}) {
    write_bytes(dir / "t.pt", LegacyWriter::file({}, {}, name));
    const std::string m =
        message_of<ModelError>([&] { ggcnn::read_torch_legacy_state_dict(dir / "t.pt"); });
    EXPECT_NE(m.find(std::string("unsupported Python global ") + name), std::string::npos) << m;
  }
}

TEST(TorchLegacyImport, UnknownOpcodeIsRefusedWithItsOffset) {
  ScratchDir dir;
  write_bytes(dir / "t.pt", std::string("\x80\x02\xff.", 4));
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::read_torch_legacy_state_dict(dir / "t.pt"); });
  EXPECT_NE(msg.find("opcode 0xff at offset 2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown or unsupported opcode"), std::string::npos) << msg;
}

TEST(TorchLegacyImport, PickleWithoutTorchMagicIsRefused) {
  ScratchDir dir;
  write_bytes(dir / "t.pt", std::string("\x80\x02K\x05.", 5));
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::read_torch_legacy_state_dict(dir / "t.pt"); });
  EXPECT_NE(msg.find("bad magic number"), std::string::npos) << msg;
}

// --- state_dict -> NetworkModel ------------------------------------------------------

std::vector<ggcnn::StateDictTensor> zero_state_dict(Architecture arch) {
  std::vector<ggcnn::StateDictTensor> out;
  const ggcnn::NetworkModel layout = ggcnn::make_layout(arch);
  auto add = [&](const ggcnn::Layer& l) {
    if (l.weights.empty()) return;
    const std::int64_t k = l.kernel;
    const bool conv = l.kind == ggcnn::LayerKind::conv;
    out.push_back(
        {l.name + ".weight",
         {conv ? l.out_channels : l.in_channels, conv ? l.in_channels : l.out_channels, k, k},
         l.weights});
    out.push_back({l.name + ".bias", {l.out_channels}, l.bias});
  };
  for (const auto& l : layout.trunk) add(l);
  for (const auto& l : layout.heads) add(l);
  return out;
}

TEST(StateDict, CompleteStateDictsOfBothArchitecturesAreAccepted) {
  EXPECT_EQ(
      ggcnn::model_from_state_dict(zero_state_dict(Architecture::ggcnn), {}, "t").parameter_count(),
      62420);
  EXPECT_EQ(ggcnn::model_from_state_dict(zero_state_dict(Architecture::ggcnn2), {}, "t")
                .parameter_count(),
            66676);
}

TEST(StateDict, MissingTensorIsNamed) {
  auto sd = zero_state_dict(Architecture::ggcnn);
  std::erase_if(sd, [](const auto& t) { return t.name == "convt2.bias"; });
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::model_from_state_dict(sd, {}, "src"); });
  EXPECT_EQ(msg, "src: missing tensor convt2.bias");
}

TEST(StateDict, WrongShapeIsNamedWithBothShapes) {
  auto sd = zero_state_dict(Architecture::ggcnn);
  for (auto& t : sd) {
    if (t.name == "convt1.weight") t.shape = {8, 8, 9, 1};
  }
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::model_from_state_dict(sd, {}, "src"); });
  EXPECT_EQ(msg, "src: tensor convt1.weight has shape [8, 8, 9, 1], expected [8, 8, 3, 3]");
}

TEST(StateDict, ExtraTensorIsNamed) {
  auto sd = zero_state_dict(Architecture::ggcnn2);
  sd.push_back({"features.99.weight", {1}, {0.0f}});
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::model_from_state_dict(sd, {}, "src"); });
  EXPECT_NE(msg.find("unexpected tensor features.99.weight"), std::string::npos) << msg;
}

TEST(StateDict, UnrecognisedTensorNamesAreRefused) {
  std::vector<ggcnn::StateDictTensor> sd = {{"module.conv1.weight", {1}, {0.0f}}};
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::model_from_state_dict(sd, {}, "src"); });
  EXPECT_NE(msg.find("cannot tell the architecture"), std::string::npos) << msg;
}

}  // namespace
