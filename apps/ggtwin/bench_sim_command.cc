// `ggtwin bench sim [--steps N] [--seed S] [--json]`: physics steps per second of the
// household scene (12 objects dropped into the workspace, then N timed steps, no
// rendering) and the real-time factor (simulated seconds per wall second); then the
// wall time of one scripted open-loop grasp trial through the sim_world, sim_arm and
// sim_gripper plugins (descend onto a 40 mm box, close, lift 10 cm, hold, lift test).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "ggtwin/plugin_registry.h"
#include "ggtwin/rig.h"
#include "ggtwin/scenario.h"
#include "ggtwin/sim/box_drop.h"
#include "ggtwin/sim/bullet_world.h"
#include "ggtwin/sim/lift_test.h"
#include "ggtwin/sim/object_manifest.h"

namespace ggtwin::cli {
namespace {

struct BenchSimArgs {
  int steps = 4800;
  std::uint64_t seed = 1;
  bool json = false;
};

struct GraspTrial {
  double wall_s = 0.0;   // the trial itself (not loading the plugins)
  double sim_s = 0.0;    // simulated time of the trial
  bool success = false;  // the world's lift test
  std::string reason;
};

// One scripted open-loop top-down grasp of a 40 mm, 100 g box.
GraspTrial grasp_trial(std::uint64_t seed) {
  const Scenario sc = parse_scenario(
      "protocol: {kind: smoke}\n"
      "world: {plugin: sim_world, placement: none}\n"
      "arm: {plugin: sim_arm, start_xyz_m: [0.45, 0.0, 0.12]}\n"
      "gripper: sim_gripper\n",
      "<bench sim grasp trial>");
  const PluginRegistry registry = PluginRegistry::discover();
  Rig rig(sc, registry, seed);
  auto& world = dynamic_cast<sim::PhysicsWorld&>(*rig.world());
  sim::ObjectSpec box;
  box.name = "bench_box";
  box.mass_kg = 0.1;
  box.friction = 0.9;
  sim::ShapePart part;
  part.kind = sim::ShapePart::Kind::box;
  part.size_m = Eigen::Vector3d::Constant(0.04);
  box.parts.push_back(part);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, 0.02);
  world.add_object(box, T);
  Arm& arm = rig.arm();
  Gripper& gripper = rig.gripper();
  const double t_sim0 = world.clock().now_s();
  const auto t0 = std::chrono::steady_clock::now();
  auto run = [&](double seconds) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / world.step_s())); ++i) world.step();
  };
  auto move_to_z = [&](double z) {
    for (int i = 0; i < 5000; ++i) {
      const double dz = z - arm.T_base_tool().translation().z();
      if (std::abs(dz) < 5e-4) break;
      Twist v = Twist::zero();
      v.linear_mps.z() = std::clamp(4.0 * dz, -0.05, 0.05);
      arm.command_twist(v);
      world.step();
    }
    arm.stop();
  };
  run(0.2);
  move_to_z(0.025);
  gripper.command_width(0.0, 20.0);
  run(0.8);
  const auto robot = world.robot("mico");
  const sim::FingerBodies fingers = sim::finger_bodies(*robot);
  sim::LiftTest lift;
  lift.begin(world, fingers);
  move_to_z(0.125);
  run(0.5);
  const sim::LiftOutcome out = lift.end(world, fingers);
  GraspTrial g;
  g.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  g.sim_s = world.clock().now_s() - t_sim0;
  g.success = out.success;
  g.reason = out.reason;
  return g;
}

int run_bench_sim(const BenchSimArgs& a) {
  const auto manifest = sim::load_object_manifest(sim::default_objects_dir() / "household.yaml");
  sim::BulletWorld world;
  sim::drop_objects(world, manifest.objects, a.seed);
  const double settled_at_s = world.clock().now_s();
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < a.steps; ++i) world.step();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double steps_per_s = a.steps / wall_s;
  const double realtime_factor = steps_per_s * world.step_s();
  const GraspTrial trial = grasp_trial(a.seed);
  if (a.json) {
    nlohmann::json out{{"scene", "household (12 objects, box drop)"},
                       {"objects", manifest.objects.size()},
                       {"step_s", world.step_s()},
                       {"solver_iterations", world.config().solver_iterations},
                       {"steps", a.steps},
                       {"wall_s", wall_s},
                       {"steps_per_s", steps_per_s},
                       {"realtime_factor", realtime_factor},
                       {"drop_settle_sim_s", settled_at_s},
                       {"grasp_trial",
                        {{"wall_s", trial.wall_s},
                         {"sim_s", trial.sim_s},
                         {"realtime_factor", trial.sim_s / trial.wall_s},
                         {"success", trial.success},
                         {"reason", trial.reason}}}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "household scene, " << manifest.objects.size() << " objects, step "
              << world.step_s() * 1e3 << " ms, " << world.config().solver_iterations
              << " solver iterations\n"
              << a.steps << " steps in " << wall_s << " s: " << steps_per_s << " steps/s, "
              << realtime_factor << "x real time\n"
              << "scripted open-loop grasp trial (sim_arm + sim_gripper, 40 mm box): "
              << trial.wall_s << " s wall for " << trial.sim_s << " s simulated ("
              << trial.sim_s / trial.wall_s << "x real time), lift test: " << trial.reason << "\n";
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
