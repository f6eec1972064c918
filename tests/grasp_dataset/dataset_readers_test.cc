#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <opencv2/imgcodecs.hpp>

#include "ggtwin/dataset/augmentation.h"
#include "ggtwin/dataset/ggtwin_format.h"
#include "ggtwin/dataset/grasp_dataset.h"
#include "ggtwin/error.h"
#include "ggtwin/shared_data.h"
#include "support/skip_in_ci.h"

namespace ggtwin::dataset {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("ggtwin_readers_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A 640x480 table at 0.6 m with a 0.55 m box around (u 400, v 200).
DepthImage table_with_box() {
  DepthImage d(640, 480, 0.6f);
  for (int v = 180; v < 220; ++v) {
    for (int u = 370; u < 430; ++u) d.at(v, u) = 0.55f;
  }
  return d;
}

void write_cornell_rect(std::ofstream& out, const GraspRectangle& r) {
  out.precision(10);
  for (const auto& c : r.corners()) out << c.x() << " " << c.y() << "\n";
}

// pcd0100: depth as TIFF; pcd0101: depth only as a point cloud.
std::filesystem::path write_cornell(const std::string& name) {
  const auto dir = scratch(name);
  std::filesystem::create_directories(dir / "01");
  const GraspRectangle pos{400.0, 200.0, 0.25, 50.0, 20.0}, neg{300.0, 300.0, -1.0, 40.0, 20.0};
  for (const char* stem : {"pcd0100", "pcd0101"}) {
    std::ofstream cpos(dir / "01" / (std::string(stem) + "cpos.txt"));
    write_cornell_rect(cpos, pos);
    cpos << "NaN NaN\n1 2\n3 4\n5 6\n";  // skipped: a NaN corner
    std::ofstream cneg(dir / "01" / (std::string(stem) + "cneg.txt"));
    write_cornell_rect(cneg, neg);
  }
  const DepthImage d = table_with_box();
  cv::Mat m(d.height, d.width, CV_32F, const_cast<float*>(d.depth_m.data()));
  EXPECT_TRUE(cv::imwrite((dir / "01" / "pcd0100d.tiff").string(), m));
  std::ofstream cloud(dir / "01" / "pcd0101.txt");
  cloud << "# .PCD v.7 - Point Cloud Data file format\nFIELDS x y z rgb index\n"
           "SIZE 4 4 4 4 4\nTYPE F F F F U\nCOUNT 1 1 1 1 1\nWIDTH 2\nHEIGHT 1\n"
           "POINTS 2\nDATA ascii\n";
  cloud << "300 400 0 1.0e6 " << (200 * 640 + 400) << "\n";  // |(300, 400, 0)| mm = 0.5 m
  cloud << "0 0 600 1.0e6 " << (10 * 640 + 20) << "\n";
  return dir;
}

TEST(CornellReader, ReadsRectanglesDepthTiffAndPointCloud) {
  const auto dir = write_cornell("cornell");
  const auto ds = open_dataset("cornell:" + dir.string());
  ASSERT_EQ(ds->size(), 2u);
  EXPECT_EQ(ds->kind(), "cornell");
  EXPECT_EQ(ds->name(0), "pcd0100");

  const GraspSample a = ds->load(0);
  ASSERT_EQ(a.positives.size(), 1u);  // the NaN rectangle is skipped
  ASSERT_EQ(a.negatives.size(), 1u);
  EXPECT_NEAR(a.positives[0].u_px, 400.0, 1e-4);
  EXPECT_NEAR(a.positives[0].angle_rad, 0.25, 1e-4);
  EXPECT_NEAR(a.positives[0].opening_px, 50.0, 1e-4);
  EXPECT_NEAR(a.positives[0].jaw_px, 20.0, 1e-4);
  ASSERT_EQ(a.depth_m.width, 640);
  EXPECT_FLOAT_EQ(a.depth_m.at(200, 400), 0.55f);
  // The view: 300 px centred on the rectangles' corners (400, 200): columns 251..550.
  EXPECT_EQ(a.window.size, 300);
  EXPECT_EQ(a.window.col0, 251);
  EXPECT_EQ(a.window.row0, 51);

  const GraspSample b = ds->load(1);
  ASSERT_EQ(b.depth_m.width, 640);
  ASSERT_EQ(b.depth_m.height, 480);
  EXPECT_NEAR(b.depth_m.at(200, 400), 0.5f, 1e-6);
  EXPECT_NEAR(b.depth_m.at(10, 20), 0.6f, 1e-6);
  EXPECT_TRUE(std::isnan(b.depth_m.at(0, 0)));
  std::filesystem::remove_all(dir);
}

TEST(DatasetSpec, BadPathsKindsAndEmptyDatasetsAreInputErrors) {
  EXPECT_THROW(open_dataset("cornell:/nonexistent/ggtwin"), InputError);
  EXPECT_THROW(open_dataset("jacquard:/nonexistent/ggtwin"), InputError);
  EXPECT_THROW(open_dataset("ggtwin:/nonexistent/ggtwin"), InputError);
  EXPECT_THROW(open_dataset("imagenet:/tmp"), InputError);
  EXPECT_THROW(open_dataset("/tmp"), InputError);
  const auto empty = scratch("empty");
  EXPECT_THROW(open_dataset("cornell:" + empty.string()), InputError);
  EXPECT_THROW(open_dataset("jacquard:" + empty.string()), InputError);
  write_ggtwin_manifest(empty, 0);
  EXPECT_THROW(open_dataset("ggtwin:" + empty.string()), InputError);
  std::filesystem::remove_all(empty);
}

TEST(DatasetSplit, FirstNinetyPercentTrain) {
  const SplitIndices s = split_dataset(25);
  ASSERT_EQ(s.train.size(), 22u);
  EXPECT_EQ(s.val.front(), 22u);
  EXPECT_EQ(select_split(25, "all").size(), 25u);
  EXPECT_EQ(select_split(25, "val").size(), 3u);
  EXPECT_THROW(select_split(25, "test"), InputError);
}

TEST(GgtwinReader, SuccessfulGraspsArePositives) {
  const auto dir = scratch("ggtwin");
  GgtwinImage im;
  im.depth_m = table_with_box();
  im.intrinsics = sr300_intrinsics();
  im.grasps = {{{400.0, 200.0, 0.1, 50.0, 20.0}, true, "lifted"},
               {{200.0, 100.0, 0.0, 40.0, 20.0}, false, "missed"}};
  write_ggtwin_image(dir, 0, im);
  write_ggtwin_image(dir, 1, im);  // not counted by the manifest
  write_ggtwin_manifest(dir, 1, R"({"generator":"test"})");
  const auto ds = open_dataset("ggtwin:" + dir.string());
  ASSERT_EQ(ds->size(), 1u);
  const GraspSample s = ds->load(0);
  ASSERT_EQ(s.positives.size(), 1u);
  ASSERT_EQ(s.negatives.size(), 1u);
  EXPECT_DOUBLE_EQ(s.positives[0].u_px, 400.0);
  EXPECT_EQ(s.window.size, 400);  // the detector's centred crop
  EXPECT_THROW((void)ds->load(1), InputError);
  std::filesystem::remove_all(dir);
}

TEST(JacquardReader, ReadsTheSharedSamples) {
  const auto root = find_shared_data("jacquard_samples");
  if (!root)
    GGTWIN_SKIP_MISSING_DATA("shared data jacquard_samples not found (set GGTWIN_SHARED_DATA)");
  const auto ds = open_dataset("jacquard:" + root->string());
  ASSERT_EQ(ds->size(), 23u);
  const GraspSample s = ds->load(0);
  EXPECT_EQ(s.depth_m.width, 1024);
  EXPECT_EQ(s.depth_m.height, 1024);
  EXPECT_EQ(s.window.size, 1024);
  EXPECT_EQ(s.window.output_size, 300);
  ASSERT_FALSE(s.positives.empty());
  // First line of 0_1a9f..._grasps.txt: 470.14815;253.89551;68.2615;25.5;25.6211
  EXPECT_NEAR(s.positives[0].u_px, 470.14815, 1e-9);
  EXPECT_NEAR(s.positives[0].v_px, 253.89551, 1e-9);
  EXPECT_NEAR(s.positives[0].angle_rad, -68.2615 * std::numbers::pi / 180.0, 1e-9);
  EXPECT_NEAR(s.positives[0].opening_px, 25.5, 1e-9);
  EXPECT_NEAR(s.positives[0].jaw_px, 25.6211, 1e-9);
}

TEST(Augmentation, DeterministicAndIdenticalForDepthAndRectangles) {
  const Augmentation a = random_augmentation(7, 3, 11), b = random_augmentation(7, 3, 11);
  EXPECT_EQ(a.quarter_turns, b.quarter_turns);
  EXPECT_EQ(a.zoom, b.zoom);
  int turns_seen[4] = {0, 0, 0, 0};
  for (std::uint64_t i = 0; i < 200; ++i) {
    const Augmentation r = random_augmentation(1, 0, i);
    ASSERT_GE(r.zoom, 0.5);
    ASSERT_LT(r.zoom, 1.0);
    ++turns_seen[r.quarter_turns];
  }
  for (const int n : turns_seen) EXPECT_GT(n, 20);

  GraspSample s;
  s.depth_m = table_with_box();
  s.positives = {{400.0, 200.0, 0.0, 60.0, 40.0}};  // on the box
  s.window = crop_around(s.depth_m, 200, 380, 300, 300);
  for (int turns = 0; turns < 4; ++turns) {
    const NetworkView v = make_network_view(s, {turns, 0.6});
    ASSERT_EQ(v.positives.size(), 1u);
    const GraspRectangle& r = v.positives[0];
    // The rectangle's centre stays on the box (the raised, lower-depth region).
    const auto i = static_cast<std::size_t>(std::lround(r.v_px)) * 300 +
                   static_cast<std::size_t>(std::lround(r.u_px));
    const auto corner = static_cast<std::size_t>(5) * 300 + 5;
    EXPECT_LT(v.input[i], v.input[corner]) << "turns " << turns;
    // Zoom 0.6 of a 300 px window fed at 300 px: lengths grow by 1 / 0.6.
    EXPECT_NEAR(r.opening_px, 60.0 * 300.0 / 180.0, 1e-9);
    EXPECT_NEAR(std::abs(wrap_grasp_angle(r.angle_rad - turns * std::numbers::pi / 2)), 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace ggtwin::dataset
