#include "ggtwin/dataset/ggtwin_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "ggtwin/error.h"

namespace ggtwin::dataset {
namespace {

std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("ggtwin_format_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

GgtwinImage sample_image() {
  GgtwinImage im;
  im.depth_m = DepthImage(7, 5, 0.5f);
  im.depth_m.at(1, 2) = std::numeric_limits<float>::quiet_NaN();
  im.depth_m.at(4, 6) = 0.731f;
  im.intrinsics = sr300_intrinsics(7, 5);
  im.T_base_camera.translate(Eigen::Vector3d(0.1, -0.2, 0.6));
  im.T_base_camera.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()));
  im.grasps.push_back({{3.5, 2.0, 0.3, 40.0, 12.0}, true, "lifted"});
  im.grasps.push_back({{1.0, 4.0, -1.2, 22.5, 8.0}, false, "slipped"});
  im.meta_json = R"({"object":"mug","scene":3})";
  return im;
}

TEST(GgtwinFormat, ImageRoundTripKeepsEveryField) {
  const auto dir = scratch_dir("roundtrip");
  const GgtwinImage in = sample_image();
  write_ggtwin_image(dir, 12, in);
  write_ggtwin_manifest(dir, 13, R"({"generator":"test","seed":5})");
  EXPECT_TRUE(std::filesystem::exists(dir / "images" / "000012_depth.npy"));
  EXPECT_TRUE(std::filesystem::exists(dir / "images" / "000012_grasps.json"));

  const GgtwinManifest m = read_ggtwin_manifest(dir);
  EXPECT_EQ(m.count, 13u);
  EXPECT_NE(m.meta_json.find("\"seed\":5"), std::string::npos);

  const GgtwinImage out = read_ggtwin_image(dir, 12);
  ASSERT_EQ(out.depth_m.width, 7);
  ASSERT_EQ(out.depth_m.height, 5);
  EXPECT_TRUE(std::isnan(out.depth_m.at(1, 2)));
  EXPECT_FLOAT_EQ(out.depth_m.at(4, 6), 0.731f);
  EXPECT_DOUBLE_EQ(out.intrinsics.fx, in.intrinsics.fx);
  EXPECT_DOUBLE_EQ(out.intrinsics.cy, in.intrinsics.cy);
  EXPECT_EQ(out.intrinsics.width, 7);
  EXPECT_TRUE(out.T_base_camera.matrix().isApprox(in.T_base_camera.matrix(), 1e-15));
  ASSERT_EQ(out.grasps.size(), 2u);
  EXPECT_DOUBLE_EQ(out.grasps[0].rect.u_px, 3.5);
  EXPECT_DOUBLE_EQ(out.grasps[0].rect.angle_rad, 0.3);
  EXPECT_DOUBLE_EQ(out.grasps[0].rect.opening_px, 40.0);
  EXPECT_DOUBLE_EQ(out.grasps[0].rect.jaw_px, 12.0);
  EXPECT_TRUE(out.grasps[0].success);
  EXPECT_EQ(out.grasps[1].outcome, "slipped");
  EXPECT_FALSE(out.grasps[1].success);
  EXPECT_NE(out.meta_json.find("mug"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(GgtwinFormat, BadInputIsAnInputError) {
  const auto dir = scratch_dir("bad");
  EXPECT_THROW(read_ggtwin_manifest(dir), InputError);
  GgtwinImage im = sample_image();
  im.meta_json = "{not json";
  EXPECT_THROW(write_ggtwin_image(dir, 0, im), InputError);
  im = sample_image();
  im.grasps[0].rect.u_px = std::numeric_limits<double>::infinity();
  EXPECT_THROW(write_ggtwin_image(dir, 0, im), InputError);
  EXPECT_THROW(write_ggtwin_manifest(dir, 1, "[1,2]"), InputError);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "dataset.json") << R"({"format":"something-else","version":1,"count":1})";
  EXPECT_THROW(read_ggtwin_manifest(dir), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ggtwin::dataset
