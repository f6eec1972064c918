#include "sensor_stats.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ggtwin/dataset/mask_frames.h"
#include "ggtwin/depth_statistics.h"
#include "ggtwin/error.h"
#include "ggtwin/progress_meter.h"
#include "ggtwin/shared_data.h"

namespace ggtwin::cli {
namespace {

constexpr int kFirstBin = 2, kLastBin = 9;  // noise bins 0.2-0.3 m .. 0.9-1.0 m
constexpr std::size_t kLargePatch_px = 100;

nlohmann::json nullable(double x) { return std::isfinite(x) ? nlohmann::json(x) : nullptr; }

nlohmann::json stats_json(const DepthStatistics& s) {
  nlohmann::json noise = nlohmann::json::object();
  for (int b = kFirstBin; b <= kLastBin; ++b) {
    char key[32];
    std::snprintf(key, sizeof key, "%.1f-%.1f", b * s.bin_width_m, (b + 1) * s.bin_width_m);
    noise[key] = nullable(s.noise_sigma_m(b));
  }
  return {{"frames", s.frames},
          {"hole_fraction", s.hole_fraction()},
          {"hole_patches_per_frame",
           s.frames > 0 ? static_cast<double>(s.hole_patch_px.size()) / s.frames : 0.0},
          {"hole_patch_median_px", s.hole_patch_quantile_px(0.5)},
          {"hole_patch_p90_px", s.hole_patch_quantile_px(0.9)},
          {"hole_share_in_patches_of_100px", s.hole_share_in_patches_of(kLargePatch_px)},
          {"flying_fraction", s.flying_fraction()},
          {"depth_step_m", nullable(s.depth_step_m())},
          {"depth_p05_m", nullable(s.depth_quantile_m(0.05))},
          {"depth_p95_m", nullable(s.depth_quantile_m(0.95))},
          {"noise_sigma_m_by_depth", noise}};
}

std::string mm(double m, int decimals = 2) {
  if (!std::isfinite(m)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, m * 1000.0);
  return buf;
}

void print_row(const std::string& name, const DepthStatistics& s) {
  std::printf("%-14s %6zu %6.1f %% %8.1f %7.0f %7.0f %6.0f %% %6.2f %% %7s %5.2f-%4.2f",
              name.c_str(), s.frames, 100.0 * s.hole_fraction(),
              s.frames > 0 ? static_cast<double>(s.hole_patch_px.size()) / s.frames : 0.0,
              s.hole_patch_quantile_px(0.5), s.hole_patch_quantile_px(0.9),
              100.0 * s.hole_share_in_patches_of(kLargePatch_px), 100.0 * s.flying_fraction(),
              mm(s.depth_step_m(), 3).c_str(), s.depth_quantile_m(0.05), s.depth_quantile_m(0.95));
  for (int b = kFirstBin; b <= kLastBin; ++b) std::printf(" %5s", mm(s.noise_sigma_m(b)).c_str());
  std::printf("\n");
}

}  // namespace

int run_sensor_stats(const SensorStatsArgs& a) {
  std::filesystem::path real = a.real_dir;
  if (real.empty()) {
    const auto found = find_shared_data("real_depth");
    if (!found)
      throw InputError("--sensor-stats: no real frames (shared data real_depth/ not found under " +
                       shared_data_dir().string() + "; name a folder with --real)");
    real = *found;
  }
  if (a.twin_frames < 1 || a.twin_frames > 100000)
    throw InputError("--stats-images: must be in [1, 100000]");
  std::map<std::string, DepthStatistics> real_groups;
  DepthStatistics real_all;
  for (const auto& dir : dataset::list_mask_frames(real)) {
    const dataset::MaskFrame f = dataset::read_mask_frame(dir);
    DepthStatistics s;
    s.add(f.depth);
    real_groups[f.group].merge(s);
    real_all.merge(s);
  }
  std::ostringstream quiet;  // under --json, whose readers often take both streams
  ProgressMeter progress(a.json ? static_cast<std::ostream&>(quiet) : std::cerr, "twin frames",
                         static_cast<std::int64_t>(a.twin_frames));
  const std::vector<DepthImage> frames = sim::datagen::render_dataset_frames(
      a.twin, a.twin_frames,
      [&](std::size_t done) { progress.update(static_cast<std::int64_t>(done)); });
  progress.finish();
  DepthStatistics twin;
  for (const DepthImage& d : frames) twin.add(d);

  if (a.json) {
    nlohmann::json groups = nlohmann::json::object();
    for (const auto& [g, s] : real_groups) groups[g] = stats_json(s);
    const nlohmann::json out{
        {"real", {{"dir", real.string()}, {"all", stats_json(real_all)}, {"groups", groups}}},
        {"twin", stats_json(twin)},
        {"twin_seed", a.twin.seed}};
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::printf("%-14s %6s %8s %8s %7s %7s %8s %8s %7s %10s  noise sigma (mm), 10 cm bins from (m)\n",
              "", "frames", "holes", "patches", "median", "p90", "in>=100", "flying", "step mm",
              "z p5-p95 m");
  std::printf("%-14s %6s %8s %8s %7s %7s %8s %8s %7s %10s", "", "", "", "/frame", "px", "px", "px",
              "", "", "");
  for (int b = kFirstBin; b <= kLastBin; ++b) std::printf(" %5.1f", b * 0.1);
  std::printf("\n");
  for (const auto& [g, s] : real_groups) print_row("real " + g, s);
  print_row("real, all", real_all);
  print_row("twin", twin);
  return kExitOk;
}

}  // namespace ggtwin::cli
