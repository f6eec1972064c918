// `ggtwin bench sim [--steps N] [--seed S] [--json]`: physics steps per second of the
// household scene (12 objects dropped into the workspace, then N timed steps, no
// rendering) and the real-time factor (simulated seconds per wall second).
// TODO(robot): add the wall time of one scripted open-loop grasp trial once the sim
// arm and gripper plugins exist.
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "ggtwin/sim/bullet_world.h"
#include "ggtwin/sim/object_manifest.h"

namespace ggtwin::cli {
namespace {

struct BenchSimArgs {
  int steps = 4800;
  std::uint64_t seed = 1;
  bool json = false;
};

int run_bench_sim(const BenchSimArgs& a) {
  const auto manifest = sim::load_object_manifest(sim::default_objects_dir() / "household.yaml");
  sim::BulletWorld world;
  world.drop_objects(manifest.objects, a.seed);
  const double settled_at_s = world.clock().now_s();
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < a.steps; ++i) world.step();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double steps_per_s = a.steps / wall_s;
  const double realtime_factor = steps_per_s * world.step_s();
  if (a.json) {
    nlohmann::json out{{"scene", "household (12 objects, box drop)"},
                       {"objects", manifest.objects.size()},
                       {"step_s", world.step_s()},
                       {"solver_iterations", world.config().solver_iterations},
                       {"steps", a.steps},
                       {"wall_s", wall_s},
                       {"steps_per_s", steps_per_s},
                       {"realtime_factor", realtime_factor},
                       {"drop_settle_sim_s", settled_at_s}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "household scene, " << manifest.objects.size() << " objects, step "
              << world.step_s() * 1e3 << " ms, " << world.config().solver_iterations
              << " solver iterations\n"
              << a.steps << " steps in " << wall_s << " s: " << steps_per_s << " steps/s, "
              << realtime_factor << "x real time\n";
  }
  return 0;
}

}  // namespace

void add_bench_sim(CLI::App* bench, Runner& run) {
  auto* sim = bench->add_subcommand("sim", "Physics steps per second of the household scene");
  auto a = std::make_shared<BenchSimArgs>();
  sim->add_option("--steps", a->steps, "Timed physics steps")
      ->capture_default_str()
      ->check(CLI::Range(100, 10000000));
  sim->add_option("--seed", a->seed, "Box-drop seed")->capture_default_str();
  sim->add_flag("--json", a->json, "Print {steps_per_s, realtime_factor, ...}");
  sim->callback([&run, a] { run = [a] { return run_bench_sim(*a); }; });
}

}  // namespace ggtwin::cli
