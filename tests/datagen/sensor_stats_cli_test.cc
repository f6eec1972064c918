// `ggtwin datagen --sensor-stats`: the twin's depth imperfections beside real frames',
// measured the same way, and the randomisation's switch seen in those figures.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_process.h"
#include "ggtwin/shared_data.h"
#include "support/skip_in_ci.h"

namespace ggtwin::test {
namespace {

nlohmann::json stats(const std::string& extra) {
  const ProcessResult r =
      run_ggtwin("datagen --sensor-stats --stats-images 6 --seed 3 --json " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return nlohmann::json::parse(r.output);
}

TEST(SensorStatsCli, PrintsTheTwinBesideTheRealFrames) {
  if (!find_shared_data("real_depth"))
    GGTWIN_SKIP_MISSING_DATA("real_depth not in the shared data");
  const nlohmann::json j = stats("");
  for (const char* group : {"table", "bin"}) {
    const auto& g = j["real"]["groups"][group];
    EXPECT_GT(g["frames"].get<int>(), 5) << group;
    // The shared frames are 35-74 % invalid (SOURCES.md).
    EXPECT_GT(g["hole_fraction"].get<double>(), 0.3) << group;
    EXPECT_LT(g["hole_fraction"].get<double>(), 0.8) << group;
  }
  const auto& twin = j["twin"];
  EXPECT_EQ(twin["frames"], 6);
  for (const char* key : {"hole_fraction", "hole_patch_median_px", "hole_patch_p90_px",
                          "flying_fraction", "depth_step_m", "noise_sigma_m_by_depth"})
    EXPECT_TRUE(twin.contains(key)) << key;
  EXPECT_GT(twin["hole_fraction"].get<double>(), 0.0);
}

TEST(SensorStatsCli, TheRandomisationShowsInTheTwinsFigures) {
  if (!find_shared_data("real_depth"))
    GGTWIN_SKIP_MISSING_DATA("real_depth not in the shared data");
  const nlohmann::json on = stats(""), off = stats("--no-sensor-randomisation --no-distractors");
  // The plain SR300 quantises to 1/8 mm; other classes add 1 mm and 0.1 mm steps.
  EXPECT_NEAR(off["twin"]["depth_step_m"].get<double>(), 0.000125, 1e-6);
  EXPECT_LT(off["twin"]["flying_fraction"].get<double>(), 1e-5);  // steep slopes only
  EXPECT_GT(on["twin"]["hole_fraction"].get<double>(), off["twin"]["hole_fraction"].get<double>());
}

TEST(SensorStatsCli, AFolderWithoutFramesIsRefused) {
  const ProcessResult r =
      run_ggtwin("datagen --sensor-stats --stats-images 1 --real /nonexistent/frames");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/frames"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ggtwin::test
