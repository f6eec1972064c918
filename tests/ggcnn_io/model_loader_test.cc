#include "ggcnn/model_loader.h"

#include <gtest/gtest.h>

#include <string>

#include "ggcnn/architectures.h"
#include "ggcnn/model_error.h"
#include "ggcnn/model_file.h"
#include "io_test_support.h"

namespace {

using ggcnn::Architecture;
using ggcnn::ModelError;
using ggcnn::ModelFileFormat;
using ggcnn_io_test::message_of;
using ggcnn_io_test::ScratchDir;
using ggcnn_io_test::write_bytes;

constexpr const char* kGgcnnPt = "weights/ggcnn_cornell/ggcnn_epoch_23_cornell_statedict.pt";
constexpr const char* kGgcnn2Pt = "weights/ggcnn2_cornell/epoch_50_cornell_statedict.pt";
constexpr const char* kKerasModel = "weights/ggcnn_rss2018_keras/epoch_29_model.hdf5";

TEST(ModelLoader, DetectsFormatsByContentNotByExtension) {
  ScratchDir dir;
  ggcnn::write_model_file(dir / "model.pt", ggcnn::make_ggcnn_layout());
  write_bytes(dir / "pickle.ggcnn", "\x80\x02K\x01.");
  write_bytes(dir / "hdf5.bin", "\x89HDF\r\n\x1a\n");
  write_bytes(dir / "zip.pt", "PK\x03\x04");
  write_bytes(dir / "text.ggcnn", "hello");
  write_bytes(dir / "empty.ggcnn", "");
  EXPECT_EQ(ggcnn::detect_model_file_format(dir / "model.pt"), ModelFileFormat::ggcnn_model);
  EXPECT_EQ(ggcnn::detect_model_file_format(dir / "pickle.ggcnn"), ModelFileFormat::torch_legacy);
  EXPECT_EQ(ggcnn::detect_model_file_format(dir / "hdf5.bin"), ModelFileFormat::keras_hdf5);
  EXPECT_EQ(ggcnn::detect_model_file_format(dir / "zip.pt"), ModelFileFormat::torch_zip);
  EXPECT_EQ(ggcnn::detect_model_file_format(dir / "text.ggcnn"), ModelFileFormat::unknown);
  EXPECT_EQ(ggcnn::detect_model_file_format(dir / "empty.ggcnn"), ModelFileFormat::unknown);
}

TEST(ModelLoader, LoadsEveryOfficialWeightFile) {
  GGCNN_IO_REQUIRE_SHARED(pt, kGgcnnPt);
  GGCNN_IO_REQUIRE_SHARED(pt2, kGgcnn2Pt);
  GGCNN_IO_REQUIRE_SHARED(h5, kKerasModel);
  EXPECT_EQ(ggcnn::load_network_model(pt).architecture, Architecture::ggcnn);
  EXPECT_EQ(ggcnn::load_network_model(pt2).architecture, Architecture::ggcnn2);
  EXPECT_EQ(ggcnn::load_network_model(h5, Architecture::ggcnn).parameter_count(), 62420);
}

TEST(ModelLoader, ConvertedModelFileLoadsWithIdenticalWeights) {
  GGCNN_IO_REQUIRE_SHARED(pt, kGgcnn2Pt);
  ScratchDir dir;
  const ggcnn::NetworkModel original = ggcnn::load_network_model(pt);
  ggcnn::write_model_file(dir / "ggcnn2.ggcnn", original);
  const ggcnn::NetworkModel back =
      ggcnn::load_network_model(dir / "ggcnn2.ggcnn", Architecture::ggcnn2);
  ASSERT_EQ(back.trunk.size(), original.trunk.size());
  for (std::size_t i = 0; i < back.trunk.size(); ++i) {
    EXPECT_EQ(back.trunk[i].weights, original.trunk[i].weights) << back.trunk[i].name;
    EXPECT_EQ(back.trunk[i].bias, original.trunk[i].bias) << back.trunk[i].name;
  }
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(back.heads[i].weights, original.heads[i].weights);
}

TEST(ModelLoader, UnknownFormatIsOneClearLine) {
  ScratchDir dir;
  write_bytes(dir / "notes.txt", "hello, this is not a model\n");
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::load_network_model(dir / "notes.txt"); });
  EXPECT_NE(msg.find("notes.txt: unknown model file format"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(ModelLoader, ZipTorchArchiveIsRefusedWithAHint) {
  ScratchDir dir;
  write_bytes(dir / "new.pt", "PK\x03\x04rest of a zip");
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::load_network_model(dir / "new.pt"); });
  EXPECT_NE(msg.find("_use_new_zipfile_serialization=False"), std::string::npos) << msg;
}

TEST(ModelLoader, MissingFileIsRefusedNamingIt) {
  ScratchDir dir;
  const std::string msg =
      message_of<ModelError>([&] { ggcnn::load_network_model(dir / "absent.ggcnn"); });
  EXPECT_NE(msg.find("absent.ggcnn: cannot open"), std::string::npos) << msg;
}

TEST(ModelLoader, WrongArchitectureIsRefusedForEveryFormat) {
  GGCNN_IO_REQUIRE_SHARED(pt, kGgcnnPt);
  GGCNN_IO_REQUIRE_SHARED(h5, kKerasModel);
  ScratchDir dir;
  ggcnn::write_model_file(dir / "m.ggcnn", ggcnn::make_ggcnn_layout());
  for (const std::filesystem::path& p : {pt, h5, dir / "m.ggcnn"}) {
    const std::string msg =
        message_of<ModelError>([&] { ggcnn::load_network_model(p, Architecture::ggcnn2); });
    EXPECT_NE(msg.find("ggcnn2 was requested"), std::string::npos) << msg;
    EXPECT_NE(msg.find(p.filename().string()), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

}  // namespace
