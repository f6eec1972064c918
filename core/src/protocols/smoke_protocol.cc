// Protocol "smoke": one attempt through every role, printing what each did. Proves the
// wiring (camera -> detector -> controller -> arm/gripper, on the world's clock).
#include <nlohmann/json.hpp>

#include "ggtwin/atomic_file.h"
#include "ggtwin/control_loop.h"
#include "ggtwin/error.h"
#include "ggtwin/npy.h"
#include "ggtwin/plugin_registry.h"
#include "ggtwin/protocol.h"
#include "ggtwin/rig.h"

namespace ggtwin {
namespace {

nlohmann::json pose_json(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation();
  const Eigen::Quaterniond q(T.linear());
  return {{"xyz_m", {p.x(), p.y(), p.z()}}, {"quat_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

class SmokeProtocol final : public Protocol {
 public:
  void configure(const Params& params) override {
    max_cycles_ = params.get_int("max_cycles", 600);
    control_rate_hz_ = params.get_double("control_rate_hz", 100.0);
    if (max_cycles_ <= 0) params.fail("max_cycles", "max_cycles must be positive");
  }

  int run(RunContext& ctx) override {
    if (ctx.options.trials || !ctx.options.objects.empty())
      throw InputError("the smoke protocol runs one attempt: --trials and --objects do not apply");
    if (ctx.options.shard)
      throw InputError("the smoke protocol runs one attempt: --shard does not apply");
    Rig rig(ctx.scenario, ctx.registry, ctx.seed);
    nlohmann::json summary;
    summary["scenario"] = ctx.scenario.name;
    summary["protocol"] = "smoke";
    summary["seed"] = ctx.seed;
    for (PluginKind k : kAllPluginKinds) {
      if (rig.has(k)) {
        summary["plugins"][to_string(k)] = rig.plugin_name(k);
        ctx.out << to_string(k) << ": " << rig.plugin_name(k) << "\n";
      }
    }
    rig.controller().begin_attempt(ctx.seed);
    ControlLoop loop(rig, control_rate_hz_);
    ctx.out << "tool start " << rig.arm().T_base_tool().translation().transpose() << " m\n";
    int frames = 0;
    int unusable_frames = 0;
    std::string last_phase;
    bool finished = false;
    std::int64_t cycle = 0;
    for (; cycle < max_cycles_ && !finished; ++cycle) {
      CycleReport r = loop.cycle();
      if (r.new_frame) {
        ++frames;
        if (frames == 1 && !ctx.options.out_dir.empty()) {
          // What the camera saw first, for looking at (numpy.load) or re-running detect.
          const DepthImage& d = r.frame->image;
          write_npy(ctx.options.out_dir / "first_frame_depth_m.npy", {d.height, d.width},
                    d.depth_m.data());
          summary["first_frame_T_base_camera"] = pose_json(r.frame->T_base_camera);
        }
        if (r.detection && !r.detection->world_grasps.empty()) {
          const WorldGrasp& g = r.detection->world_grasps.front();
          const ImageGrasp& gi = r.detection->image_grasps.front();
          if (frames <= 3) {
            ctx.out << "t=" << r.time_s << " s frame " << r.frame->sequence
                    << ": best grasp at pixel (" << gi.u_px << ", " << gi.v_px
                    << ") q=" << g.quality << " -> base " << g.position_m.transpose()
                    << " m, angle " << g.angle_rad << " rad, width " << g.width_m << " m\n";
          }
          summary["detections"].push_back(
              {{"t_s", r.time_s},
               {"frame", r.frame->sequence},
               {"quality", g.quality},
               {"position_m", {g.position_m.x(), g.position_m.y(), g.position_m.z()}},
               {"angle_rad", g.angle_rad},
               {"width_m", g.width_m},
               {"pixel", {{"u_px", gi.u_px}, {"v_px", gi.v_px}}}});
        }
      }
      if (!r.detection_error.empty()) {
        if (unusable_frames++ == 0)
          ctx.out << "t=" << r.time_s << " s frame unusable: " << r.detection_error << "\n";
      }
      if (r.command.phase != last_phase) {
        ctx.out << "t=" << r.time_s << " s controller phase: " << r.command.phase << "\n";
        summary["phases"].push_back({{"t_s", r.time_s}, {"phase", r.command.phase}});
        last_phase = r.command.phase;
      }
      finished = r.command.finished;
    }
    const GripperState gs = rig.gripper().state();
    summary["cycles"] = cycle;
    summary["frames"] = frames;
    summary["unusable_frames"] = unusable_frames;
    summary["finished"] = finished;
    summary["sim_time_s"] = rig.clock().now_s();
    summary["final_tool_pose"] = pose_json(rig.arm().T_base_tool());
    summary["final_gripper_width_m"] = gs.width_m;
    ctx.out << "after " << cycle << " cycles (" << rig.clock().now_s() << " s), " << frames
            << " frames: tool at " << rig.arm().T_base_tool().translation().transpose()
            << " m, gripper " << gs.width_m << " m, " << (finished ? "finished" : "not finished")
            << "\n";
    if (!ctx.options.out_dir.empty()) {
      write_text_atomically(ctx.options.out_dir / "summary.json", summary.dump(2) + "\n");
      ctx.out << "wrote " << (ctx.options.out_dir / "summary.json").string() << "\n";
    }
    return finished ? 0 : 1;
  }

 private:
  std::int64_t max_cycles_ = 600;
  double control_rate_hz_ = 100.0;
};

const bool registered = [] {
  protocol_factories()["smoke"] = [] { return std::make_unique<SmokeProtocol>(); };
  return true;
}();

}  // namespace
}  // namespace ggtwin
