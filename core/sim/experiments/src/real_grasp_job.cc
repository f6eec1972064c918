#include "real_grasp_job.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

#include "attempt_record.h"
#include "decision_frames.h"
#include "ggtwin/control_loop.h"
#include "ggtwin/error.h"
#include "ggtwin/safety_limits.h"
#include "ggtwin/seed_derivation.h"
#include "ggtwin/sim/kinematic_error.h"
#include "start_return.h"

namespace ggtwin::sim {
namespace {

using Json = nlohmann::json;

// Waits for the next control tick on the rig's (wall) clock.
class Ticker {
 public:
  Ticker(const Rig& rig, double rate_hz) : rig_(rig), period_s_(1.0 / rate_hz) {
    next_s_ = rig.clock().now_s();
  }
  void wait() {
    next_s_ += period_s_;
    const double wait_s = next_s_ - rig_.clock().now_s();
    if (wait_s > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));
  }
  [[nodiscard]] double period_s() const { return period_s_; }

 private:
  const Rig& rig_;
  double period_s_;
  double next_s_;
};

// Commands the gripper toward `width_m` (the arm held still) until the width has
// changed by less than 0.2 mm over 0.3 s, or `timeout_s`; returns the width.
double settle_gripper(Rig& rig, double rate_hz, double width_m, double timeout_s) {
  Ticker tick(rig, rate_hz);
  Gripper& gripper = rig.gripper();
  const int window = std::max(2, static_cast<int>(std::lround(0.3 * rate_hz)));
  std::vector<double> widths;
  const double t_end = rig.clock().now_s() + timeout_s;
  while (rig.clock().now_s() < t_end) {
    rig.arm().command_twist(Twist{});
    gripper.command_width(width_m, gripper.geometry().grip_force_n);
    tick.wait();
    widths.push_back(gripper.state().width_m);
    const auto n = static_cast<int>(widths.size());
    if (n > window &&
        std::abs(widths.back() - widths[static_cast<std::size_t>(n - 1 - window)]) < 0.0002)
      break;
  }
  rig.arm().stop();
  return gripper.state().width_m;
}

Json phase_json(double t_s, const std::string& phase, const Rig& rig) {
  const GripperState gs = rig.gripper().state();
  return {{"t_s", t_s},
          {"phase", phase},
          {"tool_xyz_m", vec_json(rig.arm().T_base_tool().translation())},
          {"gripper_width_m", gs.width_m},
          {"in_contact", gs.in_contact}};
}

std::string attempt_name(const GraspJob& job, const GraspProtocolConfig& cfg) {
  return "attempt " + std::to_string(job.trial + 1) + "/" + std::to_string(cfg.trials) + " of " +
         job.object_label + " (job " + std::to_string(job.index) + ", " +
         cfg.controllers[job.controller].plugin +
         (job.sigma > 0.0 ? ", sigma " + std::to_string(job.sigma) : std::string()) + ")";
}

}  // namespace

double measure_closed_empty_width(Rig& rig, double control_rate_hz, double timeout_s) {
  const double closed = settle_gripper(rig, control_rate_hz, 0.0, timeout_s);
  settle_gripper(rig, control_rate_hz, rig.gripper().state().max_width_m, timeout_s);
  return closed;
}

void return_real_arm_to_start(Rig& rig, const Eigen::Isometry3d& T_start, double control_rate_hz,
                              double timeout_s) {
  Arm& arm = rig.arm();
  Gripper& gripper = rig.gripper();
  const SafetyLimits safety(rig.scenario().safety);
  Ticker tick(rig, control_rate_hz);
  const double t_end = rig.clock().now_s() + timeout_s;
  while (true) {
    const Eigen::Isometry3d T = arm.T_base_tool();
    const StartReturnStep step = start_return_step(T, T_start, 2.0, 0.0, 1.0);
    if (step.arrived) break;
    if (rig.clock().now_s() > t_end || !safety.armed()) {
      arm.stop();
      throw PluginError("the arm did not return to its start pose (" +
                        std::to_string(std::lround(1000.0 * step.distance_m)) + " mm away after " +
                        std::to_string(timeout_s) + " s" +
                        (safety.armed() ? std::string() : ", safety disarmed") + ")");
    }
    const Twist& v = step.twist;
    arm.command_twist(safety.limit(v, T.translation(), tick.period_s()));
    gripper.command_width(gripper.state().max_width_m, gripper.geometry().grip_force_n);
    tick.wait();
  }
  arm.stop();
}

std::vector<Json> run_real_grasp_job(const RealJobContext& ctx, const GraspJob& job) {
  const GraspProtocolConfig& cfg = ctx.config;
  Rig& rig = ctx.rig;
  const auto wall0 = SteadyTime::now();
  const std::string name = attempt_name(job, cfg);
  const std::string& object_set = cfg.object_set_of[job.objects.front()];
  ctx.console.confirm(name + ": place " + job.object_label + " (" + object_set +
                      ") in the workspace, hands clear" +
                      (cfg.moves ? "; move it by hand once the arm descends" : ""));
  const double setup_s = seconds_since(wall0);
  const auto attempt_wall0 = SteadyTime::now();

  Json rec;
  rec["rig"] = "real";
  rec["attempt_in_run"] = 0;
  rec["placement"] = Json::array({{{"object", job.object_label}, {"by", "operator"}}});
  const std::uint64_t seed = derive_seed(job.attempt_seed, 0);
  rig.controller().begin_attempt(seed);
  ControlLoop loop(rig, cfg.control_rate_hz);
  if (job.sigma > 0.0) {
    const Eigen::Matrix3d M = sample_kinematic_error(job.sigma, derive_seed(job.error_seed, 0));
    add_kinematic_error(loop, M, cfg.pose_feedback);
    rec["kinematic_error"] = {
        {"I_plus_C", {vec_json(M.row(0)), vec_json(M.row(1)), vec_json(M.row(2))}}};
    if (cfg.pose_feedback == PoseFeedback::commanded)
      rec["kinematic_error"]["pose_feedback"] = "commanded";
  }
  const double t0 = rig.clock().now_s();
  DecisionWatch watch;
  DecisionFrames frames;  // every frame the detector was given, for `ggtwin compare --html`
  std::string phase, gave_up;
  Json phases = Json::array();
  Json hints = Json::array();
  bool finished = false, lift_started = false;
  double min_tool_z = rig.arm().T_base_tool().translation().z();
  std::int64_t cycles = 0;
  while (true) {
    const double t = rig.clock().now_s() - t0;
    if (t > cfg.max_attempt_s) {
      hints.push_back("attempt timed out");
      break;
    }
    const CycleReport r = loop.cycle();
    ++cycles;
    watch.observe(r);
    if (r.new_frame && r.frame)
      frames.add(rig.clock().now_s() - t0, *r.frame, r.detection ? &*r.detection : nullptr);
    min_tool_z = std::min(min_tool_z, rig.arm().T_base_tool().translation().z());
    if (r.command.phase != phase) {
      phase = r.command.phase;
      phases.push_back(phase_json(t, phase, rig));
    }
    lift_started = lift_started || r.command.stage == AttemptStage::lift;
    if (r.command.finished) {
      finished = true;
      gave_up = r.command.gave_up_reason;
      break;
    }
  }
  rig.arm().stop();
  // Hold at the top before judging, as in the twin; the fingers keep their command.
  if (finished && gave_up.empty() && lift_started) {
    Ticker tick(rig, cfg.control_rate_hz);
    const double t_hold = rig.clock().now_s() + cfg.lift_hold_s;
    while (rig.clock().now_s() < t_hold) tick.wait();
  }
  const GripperState gs = rig.gripper().state();
  const bool holds = gs.width_m > ctx.closed_empty_width_m + kHeldWidthMargin_m;
  std::string gripper_outcome;
  if (!gave_up.empty())
    gripper_outcome = gave_up;
  else if (!finished)
    gripper_outcome = "attempt timed out";
  else
    gripper_outcome = holds ? "held" : "missed";  // closed on nothing: missed or dropped
  rec["gripper_check"] = {{"width_m", gs.width_m},
                          {"closed_empty_width_m", ctx.closed_empty_width_m},
                          {"holds", holds},
                          {"outcome", gripper_outcome}};
  std::string outcome = gripper_outcome;
  rec["outcome_source"] = "gripper";
  if (ctx.ask_outcome) {
    const OperatorLabel label = ctx.console.ask_outcome(name, gripper_outcome);
    rec["operator"] = {{"outcome", label.outcome}, {"note", label.note}};
    outcome = label.outcome;
    rec["outcome_source"] = "operator";
  }
  rec["success"] = outcome == "held";
  rec["outcome"] = outcome;
  rec["hints"] = hints;
  rec["grasp"] = watch.grasp_json(t0);
  rec["trace"] = {{"cycles", cycles},
                  {"sim_time_s", rig.clock().now_s() - t0},
                  {"phases", phases},
                  {"min_tool_z_m", min_tool_z},
                  {"final_tool_pose", pose_json(rig.arm().T_base_tool())},
                  {"final_gripper_width_m", gs.width_m}};
  watch.add_counts(rec["trace"]);
  if (const std::string f = watch.save_decision_frame(ctx.frames_dir, job.index, 0); !f.empty())
    rec["frame_file"] = f;
  if (const std::string f = frames.save(ctx.frames_dir, job.index, 0); !f.empty())
    rec["decision_frames_file"] = f;
  rec["timing"] = watch.timing_json(attempt_wall0);

  std::vector<Json> records{std::move(rec)};
  add_job_head(records, cfg, ctx.scenario_name, job, "");
  records[0]["timing"]["job_setup_wall_s"] = setup_s;
  records[0]["timing"]["job_wall_s"] = seconds_since(wall0);
  return records;
}

void clear_real_attempt(const RealJobContext& ctx, const nlohmann::json& record) {
  if (record.at("gripper_check").value("holds", false))
    ctx.console.confirm("take " + record.value("object", "the object") +
                        " from the fingers: they open");
  return_real_arm_to_start(ctx.rig, ctx.T_start, ctx.config.control_rate_hz);
}

}  // namespace ggtwin::sim
