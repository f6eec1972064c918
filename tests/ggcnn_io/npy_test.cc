#include "ggtwin/npy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "io_test_support.h"

namespace {

using ggcnn_io_test::message_of;
using ggcnn_io_test::read_bytes;
using ggcnn_io_test::ScratchDir;
using ggcnn_io_test::write_bytes;
using ggtwin::NpyError;

// A hand-made .npy file: magic, version, header length, header text, data bytes.
std::string npy_bytes(int major, const std::string& header, const std::string& data) {
  std::string out = "\x93NUMPY";
  out.push_back(static_cast<char>(major));
  out.push_back('\0');
  const std::size_t n = header.size();
  const int length_bytes = major == 1 ? 2 : 4;
  for (int i = 0; i < length_bytes; ++i) out.push_back(static_cast<char>((n >> (8 * i)) & 0xff));
  return out + header + data;
}

template <typename T>
std::string raw(const std::vector<T>& values) {
  std::string s(values.size() * sizeof(T), '\0');
  std::memcpy(s.data(), values.data(), s.size());
  return s;
}

TEST(Npy, RoundTripPreservesShapeAndEveryBit) {
  ScratchDir dir;
  std::vector<float> values = {0.0f,
                               -0.0f,
                               1.5f,
                               -3.25e-38f,
                               std::numeric_limits<float>::infinity(),
                               std::numeric_limits<float>::quiet_NaN(),
                               std::numeric_limits<float>::denorm_min(),
                               1e30f};
  values.resize(24, 7.0f);
  const std::vector<std::int64_t> shape = {2, 3, 4};
  ggtwin::write_npy(dir / "a.npy", shape, values.data());
  const ggtwin::NpyArray back = ggtwin::read_npy(dir / "a.npy");
  EXPECT_EQ(back.shape, shape);
  ASSERT_EQ(back.data.size(), values.size());
  EXPECT_EQ(std::memcmp(back.data.data(), values.data(), values.size() * sizeof(float)), 0);
}

TEST(Npy, WritesNumpyCompatibleVersion1HeaderAlignedTo64Bytes) {
  ScratchDir dir;
  const float v[3] = {1, 2, 3};
  ggtwin::write_npy(dir / "a.npy", {3}, v);
  const std::string bytes = read_bytes(dir / "a.npy");
  ASSERT_GE(bytes.size(), 10u);
  EXPECT_EQ(bytes.substr(0, 6), "\x93NUMPY");
  EXPECT_EQ(bytes[6], 1);
  EXPECT_EQ(bytes[7], 0);
  const std::size_t header_length =
      static_cast<unsigned char>(bytes[8]) + 256u * static_cast<unsigned char>(bytes[9]);
  EXPECT_EQ((10 + header_length) % 64, 0u);
  EXPECT_EQ(bytes.size(), 10 + header_length + 12);
  const std::string header = bytes.substr(10, header_length);
  EXPECT_NE(header.find("'descr': '<f4'"), std::string::npos) << header;
  EXPECT_NE(header.find("'shape': (3,)"), std::string::npos) << header;
  EXPECT_EQ(header.back(), '\n');
}

TEST(Npy, ZeroDimensionalAndEmptyArraysRoundTrip) {
  ScratchDir dir;
  const float scalar = 42.0f;
  ggtwin::write_npy(dir / "s.npy", {}, &scalar);
  const ggtwin::NpyArray s = ggtwin::read_npy(dir / "s.npy");
  EXPECT_TRUE(s.shape.empty());
  ASSERT_EQ(s.data.size(), 1u);
  EXPECT_EQ(s.data[0], 42.0f);

  ggtwin::write_npy(dir / "e.npy", {0, 5}, nullptr);
  const ggtwin::NpyArray e = ggtwin::read_npy(dir / "e.npy");
  EXPECT_EQ(e.shape, (std::vector<std::int64_t>{0, 5}));
  EXPECT_TRUE(e.data.empty());
}

TEST(Npy, ReadsFloat64Uint16AndInt32AsFloat) {
  ScratchDir dir;
  write_bytes(dir / "d.npy",
              npy_bytes(1, "{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }\n",
                        raw(std::vector<double>{0.5, -2.0})));
  write_bytes(dir / "u.npy",
              npy_bytes(1, "{'descr': '<u2', 'fortran_order': False, 'shape': (1, 2), }",
                        raw(std::vector<std::uint16_t>{65535, 7})));
  write_bytes(dir / "i.npy",
              npy_bytes(1, "{\"descr\": \"<i4\", \"shape\": (3,), \"fortran_order\": False}",
                        raw(std::vector<std::int32_t>{-5, 0, 123456})));
  EXPECT_EQ(ggtwin::read_npy(dir / "d.npy").data, (std::vector<float>{0.5f, -2.0f}));
  const ggtwin::NpyArray u = ggtwin::read_npy(dir / "u.npy");
  EXPECT_EQ(u.shape, (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(u.data, (std::vector<float>{65535.0f, 7.0f}));
  EXPECT_EQ(ggtwin::read_npy(dir / "i.npy").data, (std::vector<float>{-5.0f, 0.0f, 123456.0f}));
}

TEST(Npy, ReadsFormatVersions2And3) {
  ScratchDir dir;
  const std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (2,), }\n";
  write_bytes(dir / "v2.npy", npy_bytes(2, header, raw(std::vector<float>{1, 2})));
  write_bytes(dir / "v3.npy", npy_bytes(3, header, raw(std::vector<float>{3, 4})));
  EXPECT_EQ(ggtwin::read_npy(dir / "v2.npy").data, (std::vector<float>{1, 2}));
  EXPECT_EQ(ggtwin::read_npy(dir / "v3.npy").data, (std::vector<float>{3, 4}));
}

TEST(Npy, RefusesFortranOrder) {
  ScratchDir dir;
  write_bytes(dir / "f.npy",
              npy_bytes(1, "{'descr': '<f4', 'fortran_order': True, 'shape': (2,), }",
                        raw(std::vector<float>{1, 2})));
  const std::string msg = message_of<NpyError>([&] { ggtwin::read_npy(dir / "f.npy"); });
  EXPECT_NE(msg.find("fortran_order"), std::string::npos) << msg;
  EXPECT_NE(msg.find("f.npy"), std::string::npos) << msg;
}

TEST(Npy, RefusesUnsupportedDtypeNamingIt) {
  ScratchDir dir;
  write_bytes(dir / "b.npy",
              npy_bytes(1, "{'descr': '>f4', 'fortran_order': False, 'shape': (1,), }",
                        raw(std::vector<float>{1})));
  const std::string msg = message_of<NpyError>([&] { ggtwin::read_npy(dir / "b.npy"); });
  EXPECT_NE(msg.find("unsupported dtype '>f4'"), std::string::npos) << msg;
}

TEST(Npy, RefusesBadMagic) {
  ScratchDir dir;
  write_bytes(dir / "m.npy", "PK\x03\x04 not numpy at all");
  const std::string msg = message_of<NpyError>([&] { ggtwin::read_npy(dir / "m.npy"); });
  EXPECT_NE(msg.find("bad magic"), std::string::npos) << msg;
}

TEST(Npy, RefusesTruncatedDataAndHeader) {
  ScratchDir dir;
  const float v[4] = {1, 2, 3, 4};
  ggtwin::write_npy(dir / "a.npy", {4}, v);
  const std::string bytes = read_bytes(dir / "a.npy");
  write_bytes(dir / "short_data.npy", bytes.substr(0, bytes.size() - 1));
  write_bytes(dir / "short_header.npy", bytes.substr(0, 30));
  write_bytes(dir / "short_prefix.npy", bytes.substr(0, 7));
  for (const char* name : {"short_data.npy", "short_header.npy", "short_prefix.npy"}) {
    const std::string msg = message_of<NpyError>([&] { ggtwin::read_npy(dir / name); });
    EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
    EXPECT_NE(msg.find(name), std::string::npos) << msg;
  }
}

TEST(Npy, AHeaderClaimingATrillionElementsIsRefusedNotAllocated) {
  ScratchDir dir;
  // 10^12 float32 would be 4 TB; the file holds 4 bytes of data.
  write_bytes(
      dir / "huge.npy",
      npy_bytes(1, "{'descr': '<f4', 'fortran_order': False, 'shape': (1000000, 1000000), }\n",
                raw(std::vector<float>{1.0f})));
  const std::string msg = message_of<NpyError>([&] { ggtwin::read_npy(dir / "huge.npy"); });
  EXPECT_NE(msg.find("huge.npy"), std::string::npos) << msg;
  // Counts that overflow 64 bits are refused as well.
  write_bytes(dir / "overflow.npy",
              npy_bytes(1,
                        "{'descr': '<f4', 'fortran_order': False, 'shape': (4294967296, "
                        "4294967296, 4294967296), }\n",
                        raw(std::vector<float>{1.0f})));
  const std::string msg2 = message_of<NpyError>([&] { ggtwin::read_npy(dir / "overflow.npy"); });
  EXPECT_NE(msg2.find("overflow.npy"), std::string::npos) << msg2;
}

TEST(Npy, RefusesTrailingBytesAfterTheData) {
  ScratchDir dir;
  const float v[1] = {1};
  ggtwin::write_npy(dir / "a.npy", {1}, v);
  write_bytes(dir / "long.npy", read_bytes(dir / "a.npy") + "xx");
  const std::string msg = message_of<NpyError>([&] { ggtwin::read_npy(dir / "long.npy"); });
  EXPECT_NE(msg.find("2 unexpected bytes"), std::string::npos) << msg;
}

TEST(Npy, RefusesMalformedHeader) {
  ScratchDir dir;
  write_bytes(dir / "h.npy",
              npy_bytes(1, "{'descr': '<f4', 'shape': (2,), }", raw(std::vector<float>{1, 2})));
  write_bytes(dir / "g.npy", npy_bytes(1, "{'descr': '<f4' 'fortran_order': False}", ""));
  EXPECT_NE(message_of<NpyError>([&] { ggtwin::read_npy(dir / "h.npy"); }).find("lacks"),
            std::string::npos);
  EXPECT_NE(message_of<NpyError>([&] { ggtwin::read_npy(dir / "g.npy"); }).find("malformed header"),
            std::string::npos);
}

TEST(Npy, WriteRefusesShapeDataMismatchAndLeavesNoFile) {
  ScratchDir dir;
  ggtwin::NpyArray a;
  a.shape = {2, 2};
  a.data = {1, 2, 3};
  const std::string msg = message_of<NpyError>([&] { ggtwin::write_npy(dir / "x.npy", a); });
  EXPECT_NE(msg.find("does not match"), std::string::npos) << msg;
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Npy, OverwriteReplacesTheFileAndLeavesNoTemporary) {
  ScratchDir dir;
  const float one[1] = {1};
  const float two[2] = {2, 3};
  ggtwin::write_npy(dir / "a.npy", {1}, one);
  ggtwin::write_npy(dir / "a.npy", {2}, two);
  EXPECT_EQ(ggtwin::read_npy(dir / "a.npy").data, (std::vector<float>{2, 3}));
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.npy"}));
}

TEST(Npy, WriteIntoMissingDirectoryFailsNamingTheFile) {
  ScratchDir dir;
  const float one[1] = {1};
  const std::string msg =
      message_of<NpyError>([&] { ggtwin::write_npy(dir / "no/such/dir/a.npy", {1}, one); });
  EXPECT_NE(msg.find("a.npy"), std::string::npos) << msg;
}

TEST(Npy, MissingFileIsReportedByName) {
  ScratchDir dir;
  const std::string msg = message_of<NpyError>([&] { ggtwin::read_npy(dir / "absent.npy"); });
  EXPECT_NE(msg.find("absent.npy"), std::string::npos) << msg;
}

}  // namespace
