// `ggtwin bench train [--steps N] [--batch B] [--arch A] [--json]`: median time of one
// training step (forward, backward, Adam) and images/s, for 1 and 2 threads.
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "ggcnn/architectures.h"
#include "ggtwin/error.h"
#ifdef GGTWIN_WITH_TRAINING
#include "ggcnn/train/train_bench.h"
#endif

namespace ggtwin::cli {
namespace {

struct BenchTrainArgs {
  int steps = 10;
  int batch = 8;
  std::string arch = "ggcnn";
  bool json = false;
};

int run_bench_train(const BenchTrainArgs& a) {
#ifdef GGTWIN_WITH_TRAINING
  nlohmann::json runs = nlohmann::json::array();
  for (const int threads : {1, 2}) {
    const auto r =
        ggcnn::train::bench_training(ggcnn::parse_architecture(a.arch), a.batch, threads, a.steps);
    if (!a.json) {
      std::cout << a.arch << " training, batch " << a.batch << ", " << threads
                << " thread(s): median " << r.median_ms << " ms per step (CPU " << r.median_cpu_ms
                << " ms), " << r.images_per_s << " images/s (" << a.steps << " steps)\n";
    }
    runs.push_back({{"threads", threads},
                    {"batch", a.batch},
                    {"median_step_ms", r.median_ms},
                    {"median_step_cpu_ms", r.median_cpu_ms},
                    {"images_per_s", r.images_per_s},
                    {"step_ms", r.step_ms}});
  }
  if (a.json) std::cout << nlohmann::json{{"arch", a.arch}, {"runs", runs}}.dump(2) << "\n";
  return kExitOk;
#else
  (void)a;
  std::cerr << "ggtwin: error: this build has no training (libtorch was not found)\n";
  return kExitFailure;
#endif
}

}  // namespace

void add_bench_train(CLI::App* bench, Runner& run) {
  auto* cmd = bench->add_subcommand("train", "GG-CNN training step time, 1 and 2 threads");
  auto a = std::make_shared<BenchTrainArgs>();
  cmd->add_option("--steps", a->steps, "Timed steps per thread count (after 2 warm-up steps)")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--batch", a->batch, "Batch size")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_option("--arch", a->arch, "ggcnn or ggcnn2")
      ->capture_default_str()
      ->check(CLI::IsMember({"ggcnn", "ggcnn2"}));
  cmd->add_flag("--json", a->json, "Print {arch, runs: [{threads, median_step_ms, images_per_s}]}");
  cmd->callback([&run, a] { run = [a] { return run_bench_train(*a); }; });
}

}  // namespace ggtwin::cli
