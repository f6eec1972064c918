// Camera "sim_camera": the simulated SR300 on the wrist. Renders the PhysicsWorld
// (PluginContext::world) from the pose last given to set_mount_pose, at rate_hz of the
// run's (simulated) clock, and applies the SR300 imperfections (sr300_model.h).
//
// Timing: a frame is due every 1/rate_hz s from activation. grab() at or after a due
// time renders the world as it is now (the frame's stamp is now: what the camera saw at
// its timestamp); due times missed while nobody grabbed are skipped, not rendered late.
// With latency_s a frame becomes available latency_s after its stamp; dropped frames
// (drop_probability) are never delivered. Sequence numbers count due frames, so drops
// leave gaps. grab() returns the newest available frame not returned before.
//
// Parameters: backend (egl | raycast, default egl), allow_fallback (false: a backend
// that cannot start is an error; true: egl falls back to raycast with a warning),
// egl_platform (auto | device | surfaceless), egl_device, raycast_threads (2), near_m
// (0.01), far_m (10), rate_hz (30), intrinsics (JSON path) or fx, fy, cx, cy with width,
// height (default: the SR300 unit of sr300_intrinsics(), 640x480), and the imperfection
// parameters of Sr300Options::from_params (imperfections: false turns them all off).
#include <deque>
#include <mutex>

#include "ggtwin/depth_camera.h"
#include "ggtwin/error.h"
#include "ggtwin/sim/physics_world.h"
#include "ggtwin/sim/render_depth.h"
#include "ggtwin/sim/render_mesh.h"
#include "ggtwin/sim/sr300_model.h"

namespace {

using namespace ggtwin;

class SimCamera final : public DepthCamera {
 public:
  void configure(const PluginContext& ctx) override {
    const Params& p = ctx.params;
    world_ = dynamic_cast<sim::PhysicsWorld*>(ctx.world);
    if (!world_)
      throw ConfigError(p.mark().str() + ": " + ctx.role +
                        " (sim_camera) needs the simulation world: the world role must be a "
                        "PhysicsWorld plugin such as sim_world (" +
                        (ctx.world ? "the world given is not one" : "no world was given") + ")");
    clock_ = ctx.clock;
    seed_ = ctx.seed;
    logger_ = ctx.logger;
    rate_hz_ = p.get_double("rate_hz", 30.0, "frame rate on the run's clock (at most 1000)");
    if (!(rate_hz_ > 0.0 && rate_hz_ <= 1000.0)) p.fail("rate_hz", "must be in (0, 1000]");
    const int width = static_cast<int>(p.get_int("width", 640, "image width (1-8192)"));
    const int height = static_cast<int>(p.get_int("height", 480, "image height (1-8192)"));
    if (width < 1 || height < 1 || width > 8192 || height > 8192)
      p.fail("width", "width and height must be in 1..8192");
    if (const auto file = p.get_path_opt(
            "intrinsics", "intrinsics JSON file, instead of fx, fy, cx, cy (default: the SR300)")) {
      intrinsics_ = load_intrinsics_json(*file);
    } else {
      // Read as optional first so that describe mode lists them; given, all four are needed.
      const bool any_given =
          p.get_double_opt("fx", {"focal length along x, with fy, cx, cy", "the SR300's"}) ||
          p.get_double_opt("fy", {"focal length along y", "the SR300's"}) ||
          p.get_double_opt("cx", {"principal point, column", "the SR300's"}) ||
          p.get_double_opt("cy", {"principal point, row", "the SR300's"});
      if (any_given) {
        intrinsics_.fx = p.get_double("fx");
        intrinsics_.fy = p.get_double("fy");
        intrinsics_.cx = p.get_double("cx");
        intrinsics_.cy = p.get_double("cy");
        intrinsics_.width = width;
        intrinsics_.height = height;
      } else {
        intrinsics_ = sr300_intrinsics(width, height);
      }
    }
    if (!intrinsics_.valid()) p.fail("fx", "intrinsics need positive fx, fy, width, height");
    options_ = sim::Sr300Options::from_params(p);

    sim::DepthRendererOptions ro;
    ro.backend = p.get_string(
        "backend", "egl", "egl: OpenGL through headless EGL; raycast: Bullet ray casting (CPU)");
    if (ro.backend != "egl" && ro.backend != "raycast")
      p.fail("backend", "expected egl or raycast, got '" + ro.backend + "'");
    ro.egl_platform =
        p.get_string("egl_platform", ro.egl_platform,
                     "auto (a hardware EGL device, else Mesa surfaceless), device or surfaceless");
    ro.egl_device = static_cast<int>(p.get_int(
        "egl_device", ro.egl_device, "with egl_platform device: its index; -1: the first"));
    ro.raycast_threads = static_cast<int>(
        p.get_int("raycast_threads", ro.raycast_threads, "threads of the raycast backend (1-64)"));
    ro.near_m = p.get_double("near_m", ro.near_m,
                             "near clipping plane, not above min_range_m (near objects occlude)");
    ro.far_m = p.get_double("far_m", ro.far_m, "far clipping plane, above max_range_m");
    if (!(ro.near_m > 0.0 && ro.near_m < options_.min_range_m + 1e-12))
      p.fail("near_m", "must be positive and not above min_range_m (close objects must occlude)");
    if (!(ro.far_m > options_.max_range_m)) p.fail("far_m", "must be above max_range_m");
    if (ro.raycast_threads < 1 || ro.raycast_threads > 64)
      p.fail("raycast_threads", "must be in 1..64");
    const bool allow_fallback = p.get_bool(
        "allow_fallback", false, "true: egl falls back to raycast with a warning where EGL fails");
    render_robot_ =
        p.get_bool("render_robot", true, "false: the arm and gripper are invisible to this camera");
    if (p.describing()) return;  // describe mode: no renderer
    try {
      renderer_ = sim::make_depth_renderer(ro);
    } catch (const InputError& e) {
      if (!(allow_fallback && ro.backend == "egl"))
        throw InputError(ctx.role + " (sim_camera): " + e.what());
      if (logger_)
        logger_->warn("{}: EGL depth rendering unavailable ({}); falling back to raycast", ctx.role,
                      e.what());
      ro.backend = "raycast";
      renderer_ = sim::make_depth_renderer(ro);
    }
    if (logger_)
      logger_->info("{}: {}x{} depth at {} Hz, {}", ctx.role, intrinsics_.width, intrinsics_.height,
                    rate_hz_, renderer_->description());
  }

  void activate() override {
    next_due_s_ = clock_->now_s();
    due_index_ = 0;
    pending_.clear();
  }
  void cleanup() override {
    renderer_.reset();
    pending_.clear();
  }

  [[nodiscard]] CameraIntrinsics intrinsics() const override { return intrinsics_; }

  void set_mount_pose(const Eigen::Isometry3d& T_base_camera) override {
    std::lock_guard lock(mutex_);
    T_base_camera_ = T_base_camera;
  }

  std::optional<DepthFrame> grab() override {
    const double now = clock_->now_s();
    const double period = 1.0 / rate_hz_;
    if (now + 1e-9 >= next_due_s_) {
      const std::uint64_t index = due_index_;
      // Skip the due times nobody grabbed at; the next is the first one after now.
      const auto missed = static_cast<std::uint64_t>((now + 1e-9 - next_due_s_) / period);
      due_index_ += missed + 1;
      next_due_s_ += static_cast<double>(missed + 1) * period;
      if (!sim::sr300_frame_dropped(options_, seed_, index))
        pending_.push_back(capture(now, index));
    }
    std::optional<DepthFrame> out;
    while (!pending_.empty() && pending_.front().ready_s <= now + 1e-9) {
      out = std::move(pending_.front().frame);
      pending_.pop_front();
    }
    return out;
  }

 private:
  struct Pending {
    double ready_s;
    DepthFrame frame;
  };

  Pending capture(double now, std::uint64_t index) {
    DepthFrame f;
    {
      std::lock_guard lock(mutex_);
      f.T_base_camera = T_base_camera_;
    }
    const auto scene = sim::collect_render_scene(*world_, cache_, render_robot_);
    const sim::RenderedDepth clean = renderer_->render(scene, intrinsics_, f.T_base_camera);
    f.image = sim::apply_sr300_model(clean, intrinsics_, options_, seed_, index);
    f.intrinsics = intrinsics_;
    f.stamp_s = now;
    f.sequence = index;
    return {now + options_.latency_s, std::move(f)};
  }

  sim::PhysicsWorld* world_ = nullptr;
  const Clock* clock_ = nullptr;
  std::uint64_t seed_ = 0;
  std::shared_ptr<spdlog::logger> logger_;
  double rate_hz_ = 30.0;
  CameraIntrinsics intrinsics_;
  sim::Sr300Options options_;
  std::unique_ptr<sim::DepthRenderer> renderer_;
  sim::RenderMeshCache cache_;
  bool render_robot_ = true;  // false: the arm and gripper are invisible to this camera
  double next_due_s_ = 0.0;
  std::uint64_t due_index_ = 0;
  std::deque<Pending> pending_;
  std::mutex mutex_;
  Eigen::Isometry3d T_base_camera_ = Eigen::Isometry3d::Identity();
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(SimCamera, "sim_camera", "camera",
                       "simulated SR300 depth camera: EGL/OpenGL or Bullet ray-cast rendering "
                       "of the sim world with the SR300's noise, holes and range limits")
