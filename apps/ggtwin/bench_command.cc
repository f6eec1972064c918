// `ggtwin bench detect [--threads T] [--frames N] [--json]`: latency of the GG-CNN
// network alone and of the whole detection pipeline (640x480 depth in, base-frame
// grasps out), median and p90 over N frames after a warm-up.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "commands.h"
#include "detector_session.h"
#include "ggtwin/camera_intrinsics.h"
#include "ggtwin/error.h"

namespace ggtwin::cli {
namespace {

// A table 0.45 m below the camera with three objects and ~2 % invalid pixels (the
// SR300's edge dropouts), different noise every frame, fixed by the seed. The camera
// looks straight down from a pose, so the detector's geometric steps on its grasps
// (centring, turning, tips) are timed with the rest, as they run in the twin.
DepthFrame bench_frame(std::mt19937& rng) {
  DepthFrame f;
  f.intrinsics = sr300_intrinsics();
  f.T_base_camera.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  f.T_base_camera.translation() = Eigen::Vector3d(0.0, 0.0, 0.45);
  f.image = DepthImage(640, 480);
  std::normal_distribution<float> noise(0.0f, 0.001f);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  for (int r = 0; r < 480; ++r) {
    for (int c = 0; c < 640; ++c) {
      float d = 0.45f + 0.0001f * static_cast<float>(r - 240) / 24.0f;
      if (std::hypot(c - 250, r - 200) < 40) d = 0.40f;                           // cylinder top
      if (c > 350 && c < 450 && r > 260 && r < 300) d = 0.42f;                    // box
      if (std::abs((c - 300) - (r - 330)) < 12 && c > 260 && c < 360) d = 0.43f;  // bar
      d += noise(rng);
      if (u01(rng) < 0.02f) d = std::numeric_limits<float>::quiet_NaN();
      f.image.at(r, c) = d;
    }
  }
  return f;
}

struct Stats {
  double median = 0, p90 = 0, min = 0;
};

Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
  };
  return {at(0.5), at(0.9), v.front()};
}

struct BenchArgs {
  int threads = 2;
  int frames = 300;
  int warmup = 20;
  std::string model, arch;
  bool json = false;
};

int run_bench_detect(const BenchArgs& a) {
  std::string params = "threads: " + std::to_string(a.threads) + "\n";
  if (!a.model.empty()) params += "model: \"" + a.model + "\"\n";
  if (!a.arch.empty()) params += "arch: " + a.arch + "\n";
  DetectorSession session("ggcnn", params);
  std::mt19937 rng(7);
  // A handful of distinct frames, cycled, so frame synthesis stays out of the timing.
  std::vector<DepthFrame> frames;
  for (int i = 0; i < 8; ++i) frames.push_back(bench_frame(rng));
  std::map<std::string, std::vector<double>> samples;
  for (int i = 0; i < a.warmup + a.frames; ++i) {
    const Detection det =
        session.detector().detect(frames[static_cast<std::size_t>(i) % frames.size()]);
    if (i < a.warmup) continue;
    for (const auto& [stage, ms] : det.stage_ms) samples[stage].push_back(ms);
  }
  const Stats net = stats(samples.at("network")), all = stats(samples.at("total"));
  if (a.json) {
    nlohmann::json out{{"threads", a.threads},
                       {"frames", a.frames},
                       {"input", "640x480 depth, 400 px centred crop, 2 % invalid"},
                       {"network_ms_median", net.median},
                       {"network_ms_p90", net.p90},
                       {"pipeline_ms_median", all.median},
                       {"pipeline_ms_p90", all.p90}};
    for (const auto& [stage, v] : samples) out["stages_ms_median"][stage] = stats(v).median;
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "ggcnn detect, " << a.threads << " thread(s), " << a.frames
              << " frames (640x480 in):\n";
    for (const auto& [stage, v] : samples) {
      const Stats s = stats(v);
      std::cout << "  " << stage << ": median " << s.median << " ms, p90 " << s.p90 << " ms, min "
                << s.min << " ms\n";
    }
  }
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, Runner& run) {
  auto* bench =
      app.add_subcommand("bench", "Benchmarks (medians over many frames; machines are noisy)");
  bench->require_subcommand(1);
  auto* detect = bench->add_subcommand("detect", "GG-CNN network and whole-pipeline latency");
  auto a = std::make_shared<BenchArgs>();
  detect->add_option("--threads", a->threads, "Threads for the network")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  detect->add_option("--frames", a->frames, "Timed frames (at least 200)")
      ->capture_default_str()
      ->check(CLI::Range(200, 1000000));
  detect->add_option("--model", a->model, "Weights file (default: the detector's default)");
  detect->add_option("--arch", a->arch, "ggcnn or ggcnn2")
      ->check(CLI::IsMember({"ggcnn", "ggcnn2"}));
  detect->add_flag("--json", a->json,
                   "Print {threads, network_ms_median, pipeline_ms_median, ...}");
  detect->callback([&run, a] { run = [a] { return run_bench_detect(*a); }; });
  add_bench_sim(bench, run);
  add_bench_camera(bench, run);
  add_bench_train(bench, run);
}

}  // namespace ggtwin::cli
