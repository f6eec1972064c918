// `ggtwin detect` through the real ggcnn plugin: the JSON contract, the dumped maps,
// the overlay, and bad input refused with exit code 2 and one line.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "cli_process.h"
#include "ggtwin/npy.h"
#include "ggtwin/shared_data.h"
#include "support/skip_in_ci.h"

namespace ggtwin {
namespace {

const char* kJacquardView =
    "jacquard_samples/1a9fa4c269cfcc1b738e43095496b061/"
    "0_1a9fa4c269cfcc1b738e43095496b061_perfect_depth.tiff";
const char* kGgcnnWeights = "weights/ggcnn_cornell/ggcnn_epoch_23_cornell_statedict.pt";

#define REQUIRE_SHARED(rel)                                                        \
  const auto rel##_path = find_shared_data(rel);                                   \
  if (!rel##_path) {                                                               \
    GGTWIN_SKIP_MISSING_DATA("shared data absent: " << (shared_data_dir() / rel)); \
  }                                                                                \
  static_assert(true)

// A 640x480 scene: table at 0.45 m, a 0.05 m box in the middle.
std::filesystem::path write_scene(const std::filesystem::path& dir) {
  std::vector<float> d(640 * 480, 0.45f);
  for (int r = 220; r < 260; ++r)
    for (int c = 290; c < 350; ++c) d[static_cast<std::size_t>(r * 640 + c)] = 0.40f;
  const auto f = dir / "scene.npy";
  write_npy(f, {480, 640}, d.data());
  return f;
}

void expect_bad_input(const std::string& args, const std::string& message_part) {
  const auto r = test::run_ggtwin("detect " + args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(message_part), std::string::npos) << r.output;
}

TEST(DetectCli, JsonGivesBestFirstGraspsInInputPixelsWithCameraPoints) {
  REQUIRE_SHARED(kGgcnnWeights);
  const auto dir = test::scratch_dir("detect_json");
  const auto scene = write_scene(dir);
  const auto r = test::run_ggtwin("detect --depth " + scene.string() + " --top 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  const auto& g = j["grasps"];
  ASSERT_GE(g.size(), 1u);
  ASSERT_LE(g.size(), 3u);
  for (std::size_t i = 0; i < g.size(); ++i) {
    for (const char* k : {"row", "col", "angle", "width_px", "quality", "camera_xyz_m"})
      ASSERT_TRUE(g[i].contains(k));
    EXPECT_GE(g[i]["col"].get<double>(), 120.0);  // inside the 400 px centred crop
    EXPECT_LE(g[i]["col"].get<double>(), 520.0);
    EXPECT_GE(g[i]["row"].get<double>(), 40.0);
    EXPECT_LE(g[i]["row"].get<double>(), 440.0);
    if (i > 0) {
      EXPECT_LE(g[i]["quality"].get<double>(), g[0]["quality"].get<double>());
    }
    const double z = g[i]["camera_xyz_m"][2].get<double>();
    EXPECT_TRUE(std::abs(z - 0.40) < 0.02 || std::abs(z - 0.45) < 0.02) << z;
  }
  // GG-CNN (Cornell) puts its best grasp on the box, not on the table.
  EXPECT_NEAR(g[0]["camera_xyz_m"][2].get<double>(), 0.40, 0.01);
  EXPECT_NEAR(g[0]["col"].get<double>(), 319.5, 35.0);
  EXPECT_NEAR(g[0]["row"].get<double>(), 239.5, 25.0);
}

TEST(DetectCli, DumpMapsWritesRawAndFilteredMapsOf300x300) {
  REQUIRE_SHARED(kGgcnnWeights);
  const auto dir = test::scratch_dir("detect_dump");
  const auto scene = write_scene(dir);
  const auto r =
      test::run_ggtwin("detect --depth " + scene.string() + " --dump-maps " +
                       (dir / "maps").string() + " --overlay " + (dir / "overlay.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"raw_q", "raw_cos", "raw_sin", "raw_width", "q", "angle", "width"}) {
    const NpyArray a = read_npy(dir / "maps" / (std::string(name) + ".npy"));
    EXPECT_EQ(a.shape, (std::vector<std::int64_t>{300, 300})) << name;
  }
  // The filtered angle is half the angle of (sin, cos) before smoothing: check one pixel
  // far from edges where smoothing barely matters is at least in range.
  const NpyArray angle = read_npy(dir / "maps" / "angle.npy");
  for (float a : angle.data) ASSERT_LE(std::abs(a), static_cast<float>(M_PI / 2 + 1e-4));
  EXPECT_GT(std::filesystem::file_size(dir / "overlay.png"), 1000u);
}

TEST(DetectCli, ReadsJacquardLzwTiff) {
  REQUIRE_SHARED(kJacquardView);
  REQUIRE_SHARED(kGgcnnWeights);
  const auto r =
      test::run_ggtwin("detect --depth " + kJacquardView_path->string() + " --crop 1024 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_GE(j["grasps"].size(), 1u);
  EXPECT_GT(j["grasps"][0]["camera_xyz_m"][2].get<double>(),
            1.3);  // Jacquard's camera is ~1.5 m up
}

TEST(DetectCli, BadInputExitsTwoWithOneLine) {
  REQUIRE_SHARED(kGgcnnWeights);
  const auto dir = test::scratch_dir("detect_bad");
  std::ofstream(dir / "empty.npy").close();
  std::vector<float> nan(640 * 480, std::numeric_limits<float>::quiet_NaN()), zero(640 * 480, 0.0f);
  write_npy(dir / "nan.npy", {480, 640}, nan.data());
  write_npy(dir / "zero.npy", {480, 640}, zero.data());
  std::vector<float> rgb(20 * 20 * 3, 0.5f);
  write_npy(dir / "rgb.npy", {20, 20, 3}, rgb.data());
  std::vector<float> tiny(3 * 3, 0.5f);
  write_npy(dir / "tiny.npy", {3, 3}, tiny.data());
  std::ofstream(dir / "junk.pt") << "definitely not weights";
  const std::string scene = write_scene(dir).string();

  expect_bad_input("--depth " + (dir / "empty.npy").string(), "empty.npy");
  expect_bad_input("--depth " + (dir / "nan.npy").string(), "no valid pixel");
  expect_bad_input("--depth " + (dir / "zero.npy").string(), "no valid pixel");
  expect_bad_input("--depth " + (dir / "rgb.npy").string(), "HxW or HxWx1");
  expect_bad_input("--depth " + (dir / "missing.tiff").string(), "not found");
  expect_bad_input("--depth " + (dir / "tiny.npy").string(), "too small");
  expect_bad_input(
      "--depth " + scene + " --arch ggcnn2 --model " + find_shared_data(kGgcnnWeights)->string(),
      "ggcnn");
  expect_bad_input("--depth " + scene + " --model " + (dir / "junk.pt").string(), "junk.pt");
  expect_bad_input("--depth " + scene + " --crop 0", "crop");
}

}  // namespace
}  // namespace ggtwin
