// `ggtwin eval --dataset masks:DIR` as a user runs it: hand-made frame folders, bad input
// refused with exit 2 naming the frame, and the official weights on the real frames.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_process.h"
#include "ggtwin/npy.h"
#include "ggtwin/shared_data.h"
#include "support/skip_in_ci.h"

namespace ggtwin::test {
namespace {

namespace fs = std::filesystem;

// A 640 x 480 frame: a table at 0.5 m with a 60 x 40 mm box standing 40 mm on it, the mask
// on the box (or wherever `mask_box` says).
void write_frame(const fs::path& dir, bool write_mask = true, int mask_w = 640,
                 bool all_nan = false) {
  fs::create_directories(dir);
  const int w = 640, h = 480;
  const double fx = 600.0, cx = 320.0, cy = 240.0;
  std::vector<float> depth(static_cast<std::size_t>(w) * h, all_nan ? NAN : 0.5f);
  cv::Mat mask(480, mask_w, CV_8U, cv::Scalar(0));
  // The box top at 0.46 m: 60 mm = 78 px, 40 mm = 52 px, centred.
  for (int r = 240 - 26; r < 240 + 26; ++r) {
    for (int c = 320 - 39; c < 320 + 39; ++c) {
      if (!all_nan) depth[static_cast<std::size_t>(r) * w + c] = 0.46f;
      if (c < mask_w) mask.at<unsigned char>(r, c) = 255;
    }
  }
  write_npy(dir / "depth_m.npy", {h, w}, depth.data());
  if (write_mask) cv::imwrite((dir / "mask.png").string(), mask);
  std::ofstream(dir / "intrinsics.json")
      << nlohmann::json{{"fx", fx}, {"fy", fx}, {"cx", cx}, {"cy", cy}, {"width", w}, {"height", h}}
             .dump();
}

TEST(MaskEvalCli, ScoresHandMadeFramesAndWritesOverlays) {
  const fs::path root = scratch_dir("mask_eval_ok");
  write_frame(root / "frames" / "box_a");
  write_frame(root / "frames" / "box_b");
  write_frame(root / "frames" / "plain");
  fs::create_directories(root / "frames" / "LICENSES");  // not a frame: skipped
  const ProcessResult r = run_ggtwin("eval --dataset masks:" + (root / "frames").string() +
                                     " --json --out " + (root / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["total"], 3);
  ASSERT_EQ(j["frames"].size(), 3u);
  EXPECT_EQ(j["groups"]["box"]["total"], 2);
  EXPECT_EQ(j["groups"]["plain"]["total"], 1);
  EXPECT_EQ(j["top_k"], 3);
  EXPECT_EQ(j["tolerance_px"], 5.0);
  int hits = 0;
  for (const auto& f : j["frames"]) {
    ASSERT_FALSE(f["grasps"].empty()) << f.dump();
    const auto& best = f["grasps"][0];
    // The reported hit agrees with the reported distance and the tolerance.
    EXPECT_EQ(f["hit"].get<bool>(), best["distance_px"].get<double>() <= 5.0) << f.dump();
    if (f["hit"].get<bool>()) {
      ++hits;
      // Across a 60 x 40 mm box the fingers close around 40-72 mm of it.
      EXPECT_GT(best["object_extent_m"].get<double>(), 0.035) << f.dump();
      EXPECT_LT(best["object_extent_m"].get<double>(), 0.075) << f.dump();
    }
    EXPECT_TRUE(fs::exists(root / "out" / (f["name"].get<std::string>() + ".png")));
  }
  EXPECT_EQ(j["hits"], hits);
  // A lone box on a bare table: the detector finds it.
  EXPECT_EQ(hits, 3) << r.output;
  EXPECT_TRUE(fs::exists(root / "out" / "results.json"));
}

TEST(MaskEvalCli, BadFramesAreRefusedNamingTheFrame) {
  const fs::path root = scratch_dir("mask_eval_bad");
  write_frame(root / "no_mask" / "f_missing", false);
  write_frame(root / "size" / "f_narrow", true, 320);
  write_frame(root / "nan" / "f_allnan", true, 640, true);
  fs::create_directories(root / "empty");
  for (const auto& [dir, expect] :
       std::vector<std::pair<std::string, std::string>>{{"no_mask", "f_missing"},
                                                        {"size", "f_narrow"},
                                                        {"nan", "f_allnan"},
                                                        {"empty", "no frame"}}) {
    const ProcessResult r = run_ggtwin("eval --dataset masks:" + (root / dir).string() + " --out " +
                                       (root / ("out_" + dir)).string());
    EXPECT_EQ(r.exit_code, 2) << dir << "\n" << r.output;
    EXPECT_NE(r.output.find(expect), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(root / ("out_" + dir) / "results.json"));
  }
}

TEST(MaskEvalCli, OfficialWeightsOnTheRealFrames) {
  const auto weights =
      find_shared_data("weights/ggcnn_cornell/ggcnn_epoch_23_cornell_statedict.pt");
  const auto frames = find_shared_data("real_depth");
  if (!weights || !frames)
    GGTWIN_SKIP_MISSING_DATA("official weights or real_depth not in the shared data");
  const ProcessResult r = run_ggtwin("eval --model " + weights->string() +
                                     " --dataset masks:" + frames->string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["total"], 25);
  EXPECT_EQ(j["groups"]["table"]["total"], 10);
  EXPECT_EQ(j["groups"]["bin"]["total"], 15);
  // Measured by hand with `ggtwin detect` on each frame: 19 of 25 best grasps on the object.
  EXPECT_NEAR(j["hits"].get<int>(), 19, 1) << r.output;
  EXPECT_GE(j["hits_top_k"].get<int>(), j["hits"].get<int>());
}

// The Cornell weights fine-tuned on the twin's randomised scenes (models/README.md):
// measured 21 of 25 best grasps on the object, 11 of the bin's 15.
TEST(MaskEvalCli, FineTunedModelOnTheRealFrames) {
  const auto model = std::filesystem::path(GGTWIN_TEST_SOURCE_DIR) / ".." / "plugins" / "ggcnn" /
                     "models" / "ggcnn_cornell_twin_ft.ggcnn";
  const auto frames = find_shared_data("real_depth");
  if (!frames) GGTWIN_SKIP_MISSING_DATA("real_depth not in the shared data");
  const ProcessResult r = run_ggtwin("eval --model " + model.string() +
                                     " --dataset masks:" + frames->string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_NEAR(j["hits"].get<int>(), 21, 1) << r.output;
  EXPECT_GE(j["groups"]["bin"]["hits"].get<int>(), 10) << r.output;
}

}  // namespace
}  // namespace ggtwin::test
