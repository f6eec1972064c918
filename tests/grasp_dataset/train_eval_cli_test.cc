// `ggtwin train` and `ggtwin eval` as a user runs them: exit codes, one-line errors, and
// the official weights' score on the Jacquard samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "cli_process.h"
#include "ggtwin/shared_data.h"
#include "support/skip_in_ci.h"

namespace ggtwin::test {
namespace {

int line_count(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

TEST(TrainEvalCli, BadInputExitsTwoWithOneLine) {
  const std::string missing = "/nonexistent/ggtwin_data";
  for (const std::string& args :
       {"eval --model " + missing + ".ggcnn --dataset jacquard:" + missing,
        "train --dataset cornell:" + missing + " --epochs 1 --out " +
            (build_dir() / "tests" / "scratch" / "train_bad").string(),
        "train --dataset imagenet:" + missing + " --epochs 1 --out /tmp/x",
        "train --dataset cornell:" + missing + " --epochs 0 --out /tmp/x",
        "eval --model x --dataset cornell:" + missing + " --top 0"}) {
    const ProcessResult r = run_ggtwin(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_EQ(line_count(r.output), 1) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
  }
}

TEST(TrainEvalCli, EvalOfAMissingDatasetNamesIt) {
  const auto weights =
      find_shared_data("weights/ggcnn_cornell/ggcnn_epoch_23_cornell_statedict.pt");
  if (!weights) GGTWIN_SKIP_MISSING_DATA("official GG-CNN weights not in the shared data");
  const ProcessResult r =
      run_ggtwin("eval --model " + weights->string() + " --dataset jacquard:/nonexistent/jq");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/jq"), std::string::npos) << r.output;
}

TEST(TrainEvalCli, OfficialWeightsOnTheJacquardSamples) {
  const auto weights =
      find_shared_data("weights/ggcnn_cornell/ggcnn_epoch_23_cornell_statedict.pt");
  const auto samples = find_shared_data("jacquard_samples");
  if (!weights || !samples)
    GGTWIN_SKIP_MISSING_DATA("official weights or jacquard_samples not found");
  const ProcessResult r = run_ggtwin("eval --model " + weights->string() +
                                     " --dataset jacquard:" + samples->string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["total"], 23);
  ASSERT_EQ(j["images"].size(), 23u);
  // The original Python evaluation scores 16 of 23; allow for the small differences of
  // this pipeline (inpainting before normalising, exact polygon IoU).
  EXPECT_GE(j["correct"].get<int>(), 13);
  EXPECT_NEAR(j["accuracy"].get<double>(), j["correct"].get<double>() / 23.0, 1e-12);
  // Top-3 can only count more images correct.
  const ProcessResult r3 =
      run_ggtwin("eval --model " + weights->string() + " --dataset jacquard:" + samples->string() +
                 " --top 3 --json");
  ASSERT_EQ(r3.exit_code, 0) << r3.output;
  EXPECT_GE(nlohmann::json::parse(r3.output)["correct"].get<int>(), j["correct"].get<int>());
}

}  // namespace
}  // namespace ggtwin::test
