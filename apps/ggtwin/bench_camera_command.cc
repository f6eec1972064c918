// `ggtwin bench camera [--frames N] [--backend egl|raycast|both] [--seed S] [--no-cull] [--json]`:
// frames per second of the simulated SR300 at 640x480 on the household scene (12
// objects box-dropped by BulletWorld, camera 0.4 m above the workspace centre looking
// straight down), all imperfections on. A frame is what sim_camera does per frame:
// collect the scene's meshes and poses, render, apply the SR300 model. `fps` is the
// EGL backend's (the raycast backend's where EGL cannot start).
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "commands.h"
#include "ggtwin/error.h"
#include "ggtwin/sim/box_drop.h"
#include "ggtwin/sim/bullet_world.h"
#include "ggtwin/sim/object_manifest.h"
#include "ggtwin/sim/render_depth.h"
#include "ggtwin/sim/render_mesh.h"
#include "ggtwin/sim/sr300_model.h"

namespace ggtwin::cli {
namespace {

struct BenchCameraArgs {
  int frames = 300;
  std::string backend = "both";
  std::uint64_t seed = 1;
  bool json = false;
  int model_threads = 1;
  bool no_cull = false;
};

struct BackendResult {
  std::string backend, description, error;
  int frames = 0;
  double wall_s = 0.0, fps = 0.0, valid_fraction = 0.0;
  // Medians over the timed frames, ms: scene collection, rendering, the SR300 model.
  double collect_ms = 0.0, render_ms = 0.0, model_ms = 0.0;
};

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

BackendResult time_backend(const std::string& backend, int frames, sim::BulletWorld& world,
                           const CameraIntrinsics& k, const Eigen::Isometry3d& T_base_camera,
                           std::uint64_t seed, int model_threads, bool cull) {
  BackendResult r;
  r.backend = backend;
  sim::DepthRendererOptions ro;
  ro.backend = backend;
  ro.cull_back_faces = cull;
  std::unique_ptr<sim::DepthRenderer> renderer;
  try {
    renderer = sim::make_depth_renderer(ro);
  } catch (const InputError& e) {
    r.error = e.what();
    return r;
  }
  r.description = renderer->description();
  sim::Sr300Options options;  // all imperfections on
  options.threads = model_threads;
  sim::RenderMeshCache cache;
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  std::vector<double> collect_ms, render_ms, model_ms;
  auto frame = [&](std::uint64_t i) {
    const auto t0 = Clock::now();
    const auto scene = sim::collect_render_scene(world, cache);
    const auto t1 = Clock::now();
    const sim::RenderedDepth clean = renderer->render(scene, k, T_base_camera);
    const auto t2 = Clock::now();
    DepthImage image = sim::apply_sr300_model(clean, k, options, seed, i);
    const auto t3 = Clock::now();
    collect_ms.push_back(ms(t0, t1));
    render_ms.push_back(ms(t1, t2));
    model_ms.push_back(ms(t2, t3));
    return image;
  };
  frame(0);  // warm-up: meshes, buffers, shader compilation
  collect_ms.clear(), render_ms.clear(), model_ms.clear();
  const auto t0 = Clock::now();
  DepthImage last;
  for (int i = 0; i < frames; ++i) last = frame(static_cast<std::uint64_t>(i) + 1);
  r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  r.collect_ms = median_of(collect_ms);
  r.render_ms = median_of(render_ms);
  r.model_ms = median_of(model_ms);
  r.frames = frames;
  r.fps = frames / r.wall_s;
  std::size_t valid = 0;
  for (float d : last.depth_m) valid += DepthImage::valid(d) ? 1 : 0;
  r.valid_fraction = static_cast<double>(valid) / static_cast<double>(last.depth_m.size());
  return r;
}

int run_bench_camera(const BenchCameraArgs& a) {
  const auto manifest = sim::load_object_manifest(sim::default_objects_dir() / "household.yaml");
  sim::BulletWorld world;
  sim::drop_objects(world, manifest.objects, a.seed);
  const CameraIntrinsics k = sr300_intrinsics(640, 480);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();  // optical z down, x along -y
  T.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  T.translation() = Eigen::Vector3d(world.workspace().center_xy_m.x(),
                                    world.workspace().center_xy_m.y(), world.table_top_z_m() + 0.4);
  sim::RenderMeshCache cache;
  const auto scene = sim::collect_render_scene(world, cache);
  const std::size_t triangles = sim::triangle_count(scene);

  std::vector<BackendResult> results;
  if (a.backend == "egl" || a.backend == "both")
    results.push_back(
        time_backend("egl", a.frames, world, k, T, a.seed, a.model_threads, !a.no_cull));
  if (a.backend == "raycast" || a.backend == "both")
    results.push_back(time_backend("raycast", std::max(5, a.frames / 20), world, k, T, a.seed,
                                   a.model_threads, !a.no_cull));
  std::optional<double> fps;
  for (const auto& r : results)
    if (r.error.empty() && !fps) fps = r.fps;
  if (!fps) {
    for (const auto& r : results) std::cerr << r.backend << ": " << r.error << "\n";
    return kExitFailure;
  }
  if (a.json) {
    nlohmann::json out{{"scene", "household (12 objects, box drop), camera 0.4 m above"},
                       {"width", k.width},
                       {"height", k.height},
                       {"instances", scene.size()},
                       {"triangles", triangles},
                       {"imperfections", true},
                       {"fps", *fps}};
    for (const auto& r : results) {
      nlohmann::json b{{"description", r.description}};
      if (!r.error.empty()) {
        b["error"] = r.error;
      } else {
        b["frames"] = r.frames;
        b["wall_s"] = r.wall_s;
        b["fps"] = r.fps;
        b["ms_per_frame"] = 1e3 / r.fps;
        b["valid_fraction"] = r.valid_fraction;
        b["median_ms"] = {
            {"collect", r.collect_ms}, {"render", r.render_ms}, {"sr300_model", r.model_ms}};
      }
      out[r.backend] = b;
    }
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "household scene, " << scene.size() << " bodies, " << triangles
              << " triangles, 640x480, SR300 imperfections on\n";
    for (const auto& r : results) {
      if (!r.error.empty()) {
        std::cout << r.backend << ": unavailable: " << r.error << "\n";
        continue;
      }
      std::cout << r.backend << ": " << r.frames << " frames in " << r.wall_s << " s: " << r.fps
                << " fps (" << 1e3 / r.fps << " ms/frame), " << r.valid_fraction * 100
                << " % valid; " << r.description << "\n"
                << "  median ms per frame: collect " << r.collect_ms << ", render " << r.render_ms
                << ", SR300 model " << r.model_ms << " (" << a.model_threads << " thread(s))\n";
    }
  }
  return 0;
}

}  // namespace

void add_bench_camera(CLI::App* bench, Runner& run) {
  auto* cam = bench->add_subcommand("camera", "Simulated SR300 frames per second (640x480)");
  auto a = std::make_shared<BenchCameraArgs>();
  cam->add_option("--frames", a->frames, "Timed frames (raycast: a twentieth, at least 5)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cam->add_option("--model-threads", a->model_threads,
                  "Threads of the SR300 model (1: as each attempt of `ggtwin run` uses)")
      ->capture_default_str()
      ->check(CLI::Range(1, 2));
  cam->add_option("--backend", a->backend, "egl, raycast or both")
      ->capture_default_str()
      ->check(CLI::IsMember({"egl", "raycast", "both"}));
  cam->add_option("--seed", a->seed, "Box-drop and noise seed")->capture_default_str();
  cam->add_flag("--no-cull", a->no_cull,
                "EGL: draw back faces too (for comparison; the depth is the same)");
  cam->add_flag("--json", a->json, "Print {fps, egl: {fps, ...}, raycast: {fps, ...}, ...}");
  cam->callback([&run, a] { run = [a] { return run_bench_camera(*a); }; });
}

}  // namespace ggtwin::cli
