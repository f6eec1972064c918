// Depth and intrinsics decoding of ros_camera (the plugin's own source, built in here).
#include "ros_depth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "ggtwin/error.h"

namespace ggtwin::ros_bridge {
namespace {

sensor_msgs::Image image(const std::string& encoding, int w, int h, std::size_t px) {
  sensor_msgs::Image m;
  m.encoding = encoding;
  m.width = static_cast<std::uint32_t>(w);
  m.height = static_cast<std::uint32_t>(h);
  m.step = static_cast<std::uint32_t>(static_cast<std::size_t>(w) * px + 4);  // padded rows
  m.data.assign(static_cast<std::size_t>(m.step) * static_cast<std::size_t>(h), 0);
  return m;
}

TEST(RosDepth, Decodes16UC1MillimetresInEitherByteOrder) {
  auto m = image("16UC1", 3, 2, 2);
  m.data[0] = 0x2c;  // 300 mm, little-endian
  m.data[1] = 0x01;
  const DepthImage d = depth_from_image(m, 0.001);
  EXPECT_FLOAT_EQ(d.at(0, 0), 0.3f);
  EXPECT_TRUE(std::isnan(d.at(0, 1)));  // 0: no depth
  m.is_bigendian = 1;
  m.data[0] = 0x01;
  m.data[1] = 0x2c;
  EXPECT_FLOAT_EQ(depth_from_image(m, 0.001).at(0, 0), 0.3f);
}

TEST(RosDepth, Decodes32FC1Metres) {
  auto m = image("32FC1", 2, 2, 4);
  const float v = 0.42f;
  std::memcpy(m.data.data() + m.step, &v, 4);  // row 1, column 0
  const DepthImage d = depth_from_image(m, 0.001);
  EXPECT_FLOAT_EQ(d.at(1, 0), 0.42f);
  EXPECT_TRUE(std::isnan(d.at(0, 0)));
}

TEST(RosDepth, RefusesOtherEncodingsAndMalformedImages) {
  EXPECT_THROW((void)depth_from_image(image("rgb8", 2, 2, 3), 0.001), InputError);
  auto m = image("16UC1", 4, 4, 2);
  m.data.resize(10);
  EXPECT_THROW((void)depth_from_image(m, 0.001), InputError);
}

TEST(RosDepth, IntrinsicsFromCameraInfo) {
  sensor_msgs::CameraInfo info;
  info.width = 640;
  info.height = 480;
  info.K = {472.95, 0, 310.21, 0, 472.95, 245.26, 0, 0, 1};
  info.D = {0.1, 0.2, 0, 0, 0};
  const CameraIntrinsics in = intrinsics_from_info(info);
  EXPECT_DOUBLE_EQ(in.cx, 310.21);
  EXPECT_DOUBLE_EQ(in.fy, 472.95);
  EXPECT_DOUBLE_EQ(in.distortion[1], 0.2);
  info.K = {};
  EXPECT_THROW((void)intrinsics_from_info(info), InputError);
}

}  // namespace
}  // namespace ggtwin::ros_bridge
