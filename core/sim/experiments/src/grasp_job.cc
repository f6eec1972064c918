#include "grasp_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>

#include "attempt_evidence.h"
#include "attempt_record.h"
#include "ggtwin/control_loop.h"
#include "ggtwin/error.h"
#include "ggtwin/grasp_servo.h"
#include "ggtwin/npy.h"
#include "ggtwin/rig.h"
#include "ggtwin/seed_derivation.h"
#include "ggtwin/sim/box_drop.h"
#include "ggtwin/sim/datagen/grasp_candidates.h"
#include "ggtwin/sim/finger_side.h"
#include "ggtwin/sim/grasp_collision.h"
#include "ggtwin/sim/kinematic_error.h"
#include "ggtwin/sim/lift_grip_watch.h"
#include "ggtwin/sim/lift_test.h"
#include "start_return.h"

namespace ggtwin::sim {
namespace {

using Json = nlohmann::json;

Json placement_json(const PhysicsWorld& world) {
  Json out = Json::array();
  for (const SimObject& o : world.objects())
    out.push_back(
        {{"object", o.name},
         {"id", o.id},
         {"pose", pose_json(o.T_base_object)},
         {"in_workspace", world.workspace().contains(o.T_base_object.translation().head<2>())}});
  return out;
}

Json objects_xyz(const PhysicsWorld& world) {
  Json out = Json::object();
  for (const SimObject& o : world.objects()) out[o.name] = vec_json(o.T_base_object.translation());
  return out;
}

bool projects_into(const DepthFrame& frame, const Eigen::Vector3d& p_base) {
  const Eigen::Vector3d p = frame.T_base_camera.inverse() * p_base;
  if (p.z() <= 0.0) return false;
  const Eigen::Vector2d uv = frame.intrinsics.project(p);
  return uv.x() >= 0 && uv.y() >= 0 && uv.x() < frame.intrinsics.width &&
         uv.y() < frame.intrinsics.height;
}

int nearest_object(const PhysicsWorld& world, const Eigen::Vector3d& p) {
  int best = -1;
  double best_d = 1e9;
  for (const SimObject& o : world.objects()) {
    const double d = (o.T_base_object.translation().head<2>() - p.head<2>()).norm();
    if (d < best_d) {
      best_d = d;
      best = o.id;
    }
  }
  return best;
}

std::string object_name(const PhysicsWorld& world, int id) {
  for (const SimObject& o : world.objects())
    if (o.id == id) return o.name;
  return {};
}

// Drives the tool back to its start pose with the fingers open, between clutter
// attempts, stepping the world directly (no controller, no frames).
void return_to_start(Rig& rig, PhysicsWorld& world, const Eigen::Isometry3d& T_start,
                     double period_s) {
  Arm& arm = rig.arm();
  Gripper& gripper = rig.gripper();
  const double t_end = world.clock().now_s() + 8.0;
  while (world.clock().now_s() < t_end) {
    const StartReturnStep step = start_return_step(arm.T_base_tool(), T_start, 2.5, 0.2, 1.5);
    if (step.arrived) break;
    const Twist& v = step.twist;
    arm.command_twist(v);
    gripper.command_width(gripper.state().max_width_m, gripper.geometry().grip_force_n);
    const double t_next = world.clock().now_s() + period_s;
    while (world.clock().now_s() + 0.5 * world.step_s() < t_next) world.step();
  }
  arm.stop();
  world.settle(1.0);
}

// The replay's change to the detections (the grasp moved, turned, deepened) and to the
// controller's commands (its speed, its closing force, an opening in the lift); friction
// is the job's to change.
void apply_what_if(const WhatIf& w, ControlLoop& loop) {
  if (w.offset_x_m != 0.0 || w.offset_y_m != 0.0 || w.angle_rad != 0.0 || w.depth_m != 0.0) {
    loop.add_detection_hook([w](Detection& d) {
      for (WorldGrasp& g : d.world_grasps) {
        g.position_m += Eigen::Vector3d(w.offset_x_m, w.offset_y_m, -w.depth_m);
        g.angle_rad = wrap_grasp_angle(g.angle_rad + w.angle_rad);
      }
    });
  }
  if (w.speed_scale != 1.0 || w.force_scale != 1.0) {
    loop.add_command_hook([w](ControlCommand& c) {
      c.v_base_tool.linear_mps *= w.speed_scale;
      c.v_base_tool.angular_radps *= w.speed_scale;
      if (c.gripper == GripperCommandKind::width) c.gripper_force_limit_n *= w.force_scale;
    });
  }
  if (w.release_lift_m > 0.0) {
    // The tool's height and the widest opening come from what the controller is given;
    // from the cycle the tool is release_lift_m above where the lift began, every
    // command opens the fingers.
    struct Release {
      double tool_z_m = 0.0, max_width_m = 0.0;
      std::optional<double> lift_z_m;
      bool open = false;
    };
    auto s = std::make_shared<Release>();
    loop.add_observation_hook([s](Observation& o) {
      s->tool_z_m = o.T_base_tool.translation().z();
      s->max_width_m = o.gripper.max_width_m;
    });
    loop.add_command_hook([w, s](ControlCommand& c) {
      if (!s->lift_z_m && c.stage == AttemptStage::lift) s->lift_z_m = s->tool_z_m;
      if (s->lift_z_m && s->tool_z_m - *s->lift_z_m >= w.release_lift_m) s->open = true;
      if (!s->open) return;
      c.gripper = GripperCommandKind::width;
      c.gripper_value = s->max_width_m;
    });
  }
}

Json what_if_json(const WhatIf& w) {
  Json j = Json::object();
  if (w.friction_scale != 1.0) j["friction_scale"] = w.friction_scale;
  if (w.force_scale != 1.0) j["force_scale"] = w.force_scale;
  if (w.speed_scale != 1.0) j["speed_scale"] = w.speed_scale;
  if (w.offset_x_m != 0.0 || w.offset_y_m != 0.0) j["offset_xy_m"] = {w.offset_x_m, w.offset_y_m};
  if (w.angle_rad != 0.0) j["angle_rad"] = w.angle_rad;
  if (w.depth_m != 0.0) j["depth_m"] = w.depth_m;
  if (w.release_lift_m > 0.0) j["release_lift_m"] = w.release_lift_m;
  return j;
}

struct AttemptState {
  Json record;
  bool success = false;
  int lifted_id = -1;
};

// The robot's fingers as the protocol checks them: the joints its gripper plugin drives
// (the FCL approach check) and their links' colliders (the lift test).
struct HandParts {
  GripperLinks links;
  FingerBodies fingers;
};

// From the hand the gripper plugin registered with the world; a hand the checks cannot
// use (no registered fingers, a finger link without collision, a shape FCL cannot take)
// is a ConfigError naming the scenario, before any attempt.
HandParts hand_parts(const Scenario& scenario, const PhysicsWorld& world,
                     const std::string& robot_name, const RobotMultiBody& robot) {
  const RobotHand* hand = world.robot_hand(robot_name);
  if (hand == nullptr)
    throw ConfigError(scenario.file.string() + ": robot '" + robot_name +
                      "' has no fingers registered (the gripper must be sim_gripper)");
  HandParts out;
  out.links.left_finger_joint = hand->left_finger_joint;
  out.links.right_finger_joint = hand->right_finger_joint;
  out.links.left_pad_link = hand->left_pad_link;
  out.links.right_pad_link = hand->right_pad_link;
  out.links.tool_link = hand->tool_link;
  out.links.palm_root_link = hand->palm_root_link;
  const RobotModel& model = robot.model();
  const auto pad_of = [&](const std::string& joint, const std::string& pad) {
    const FingerSide side(model, joint, pad, out.links.tool_link);
    return model.links()[static_cast<std::size_t>(side.pad_link())].name;
  };
  try {
    out.fingers = finger_bodies(robot, pad_of(hand->left_finger_joint, hand->left_pad_link),
                                pad_of(hand->right_finger_joint, hand->right_pad_link));
    const GraspCollisionChecker probe(model, out.links);
  } catch (const InputError& e) {
    throw ConfigError(scenario.file.string() +
                      ": the grasp checks cannot use the hand: " + e.what());
  }
  return out;
}

AttemptState run_attempt(const JobContext& ctx, const GraspJob& job, Rig& rig, PhysicsWorld& world,
                         const RobotMultiBody& robot, const HandParts& parts, int attempt_in_job) {
  const GraspProtocolConfig& cfg = ctx.config;
  const auto wall0 = SteadyTime::now();
  const std::uint64_t seed =
      derive_seed(job.attempt_seed, static_cast<std::uint64_t>(attempt_in_job));
  const FingerBodies& fingers = parts.fingers;
  Json rec;
  rec["attempt_in_run"] = attempt_in_job;
  rec["placement"] = placement_json(world);

  rig.controller().begin_attempt(seed);
  ControlLoop loop(rig, cfg.control_rate_hz);
  const bool what_if =
      ctx.what_if != nullptr && !ctx.what_if->neutral() && attempt_in_job == ctx.what_if_attempt;
  if (what_if) apply_what_if(*ctx.what_if, loop);
  if (job.sigma > 0.0) {
    const Eigen::Matrix3d M = sample_kinematic_error(
        job.sigma, derive_seed(job.error_seed, static_cast<std::uint64_t>(attempt_in_job)));
    add_kinematic_error(loop, M, cfg.pose_feedback);
    rec["kinematic_error"] = {
        {"I_plus_C", {vec_json(M.row(0)), vec_json(M.row(1)), vec_json(M.row(2))}}};
    if (cfg.pose_feedback == PoseFeedback::commanded)
      rec["kinematic_error"]["pose_feedback"] = "commanded";
  }
  std::optional<PlannedMovement> movement;
  if (cfg.moves) {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    int n = 0;
    for (const SimObject& o : world.objects())
      if (world.workspace().contains(o.T_base_object.translation().head<2>())) {
        centroid += o.T_base_object.translation().head<2>();
        ++n;
      }
    if (n > 0) {
      movement = plan_movement(cfg.movement, world.workspace(), centroid / n,
                               derive_seed(seed, 0, 0x6d6f7665));
    }
  }

  const double t0 = world.clock().now_s();
  std::optional<AttemptEvidence> evidence;
  if (ctx.evidence != EvidenceRecording::none) evidence.emplace(world, fingers, t0);
  DecisionWatch watch;
  AttemptStage stage = AttemptStage::approach;
  std::string phase;
  Json phases = Json::array();
  bool lift_started = false, closed = false, contact_during_close = false, finished = false;
  bool moved = false, fcl_checked = false;
  LiftTest lift_test;
  std::string gave_up;
  Json hints = Json::array();
  double min_tool_z = rig.arm().T_base_tool().translation().z();
  LiftGripWatch grip_watch;
  const auto watch_grip = [&] {
    const GripperState gs = rig.gripper().state();
    grip_watch.update(rig.arm().T_base_tool().translation().z(), gs.in_contact, gs.grip_force_n);
  };
  while (true) {
    const double t = world.clock().now_s() - t0;
    if (t > cfg.max_attempt_s) {
      hints.push_back("attempt timed out");
      break;
    }
    if (movement && !moved && stage == AttemptStage::approach && t >= movement->at_s) {
      Json moved_objects = Json::array();
      for (const SimObject& o : world.objects()) {
        const Eigen::Isometry3d T1 = moved_pose(*movement, o.T_base_object);
        world.perturb_object(o.id, T1.translation() - o.T_base_object.translation(),
                             Eigen::AngleAxisd(movement->rotation_rad, Eigen::Vector3d::UnitZ()));
        moved_objects.push_back(o.name);
        if (watch.last_frame && !projects_into(*watch.last_frame, T1.translation()))
          hints.push_back("object moved out of view: " + o.name);
      }
      moved = true;
      rec["movement"] = {
          {"at_s", t},
          {"translation_m", movement->translation_xy_m.norm()},
          {"translation_xy_m", {movement->translation_xy_m.x(), movement->translation_xy_m.y()}},
          {"rotation_deg", movement->rotation_rad * 180.0 / std::numbers::pi},
          {"objects", moved_objects}};
    }
    CycleReport r = loop.cycle();
    min_tool_z = std::min(min_tool_z, rig.arm().T_base_tool().translation().z());
    watch.observe(r);
    const std::optional<WorldGrasp>& target = watch.target;
    if (evidence) {
      evidence->sample(world, rig.arm().T_base_tool(), rig.gripper().state(), r.command, target);
      evidence->sample_scene(rig.arm().T_base_camera());
      if (r.new_frame && r.frame)
        evidence->sample_frame(world, *r.frame, r.detection ? &*r.detection : nullptr);
    }
    // The target is final once the controller stops looking: check its approach then,
    // before the gripper has touched anything.
    if (!fcl_checked && target && !r.command.wants_frames && r.command.gave_up_reason.empty()) {
      fcl_checked = true;
      GraspCollisionChecker checker(robot.model(), parts.links);
      checker.add_world(world, true);
      // Where the controllers' defaults take the tool and how far they open (20 mm more
      // than the grasp's width). They aim 50 mm below the surface point, at least 6 mm
      // above the table (grasp_servo.h), but the descent stops where the palm meets
      // the top: checked 2 mm short of that.
      const GripperGeometry hand = rig.gripper().geometry();
      const double opening = std::min(target->width_m + kDefaultWidthMargin_m, hand.max_opening_m);
      const double depth_m = std::min(kDefaultGraspDepth_m, hand.palm_above_tool_m() - 0.002);
      const GraspCollision c = checker.check_approach(
          datagen::vertical_tool_pose(
              grasp_goal_position(target->position_m, depth_m, default_min_tool_z_m(hand)),
              target->angle_rad),
          opening, cfg.pregrasp_check_height_m);
      rec["fcl_approach"] = {{"collides", c.collides},
                             {"part", c.part},
                             {"obstacle", c.object_name},
                             {"travelled_m", c.travelled_m}};
      if (c.collides)
        hints.push_back("FCL collision on approach: " + c.part + " with " + c.object_name);
      rec["grasp_site"] = to_json(probe_grasp_site(world, target->position_m, target->angle_rad,
                                                   opening, hand.finger_width_m));
    }
    if (r.command.phase != phase) {
      phase = r.command.phase;
      const Eigen::Vector3d p_tool = rig.arm().T_base_tool().translation();
      const GripperState gs = rig.gripper().state();
      phases.push_back({{"t_s", t},
                        {"phase", phase},
                        {"tool_xyz_m", vec_json(p_tool)},
                        {"gripper_width_m", gs.width_m},
                        {"in_contact", gs.in_contact},
                        {"objects_xyz_m", objects_xyz(world)}});
    }
    if (r.command.stage != stage) {
      if (r.command.stage == AttemptStage::close) {
        if (what_if && !closed && ctx.what_if->friction_scale != 1.0)
          for (const SimObject& o : world.objects())
            world.scale_object_friction(o.id, ctx.what_if->friction_scale);
        closed = true;
      }
      if (r.command.stage == AttemptStage::lift && !lift_started) {
        lift_test.begin(world, fingers);
        grip_watch.start(rig.arm().T_base_tool().translation().z());
        if (evidence) evidence->start_lift(world);
        lift_started = true;
      }
      stage = r.command.stage;
    }
    if (stage == AttemptStage::close && r.command.gave_up_reason.empty())
      contact_during_close = contact_during_close || rig.gripper().state().in_contact;
    if (lift_started) watch_grip();
    if (r.command.finished) {
      finished = true;
      gave_up = r.command.gave_up_reason;
      break;
    }
  }
  // Hold at the top before judging, as a person would watch the lifted object.
  if (finished && gave_up.empty() && lift_started) {
    const double t_hold = world.clock().now_s() + cfg.lift_hold_s;
    while (world.clock().now_s() < t_hold) {
      const CycleReport r = loop.cycle();
      watch_grip();
      if (evidence) {
        evidence->sample(world, rig.arm().T_base_tool(), rig.gripper().state(), r.command,
                         watch.target);
        evidence->sample_scene(rig.arm().T_base_camera());
      }
    }
  }
  AttemptState out;
  LiftOutcome lift;
  if (lift_started) lift = lift_test.end(world, fingers);
  out.success = finished && gave_up.empty() && lift_started && lift.success;
  if (out.success) out.lifted_id = lift.object_id;
  std::string outcome;
  if (!gave_up.empty()) {
    outcome = gave_up;
  } else if (!finished) {
    outcome = "attempt timed out";
  } else {
    outcome = lift.reason;
  }
  if (closed && !contact_during_close) hints.push_back("no contact when closing");
  if (lift_started && !lift.success && lift.touches_left != lift.touches_right)
    hints.push_back("one finger only");
  if (lift_started && !lift.success && lift.slip_m > 0.01) hints.push_back("slip during lift");
  // Held for part of the lift, then lost (1 cm: more than the squeeze's settling).
  if (lift_started && !lift.success && !grip_watch.gripping() && grip_watch.held_to_m() > 0.01) {
    hints.push_back("dropped during lift, after " +
                    std::to_string(std::lround(1000.0 * grip_watch.held_to_m())) + " mm");
  }
  rec["success"] = out.success;
  rec["outcome"] = outcome;
  rec["hints"] = hints;
  rec["grasp"] = watch.grasp_json(t0);
  if (watch.target)
    rec["grasp"]["nearest_object"] =
        object_name(world, nearest_object(world, watch.target->position_m));
  rec["lift"] = {{"object", lift.object_name},
                 {"reason", lift.reason},
                 {"touches_left", lift.touches_left},
                 {"touches_right", lift.touches_right},
                 {"touches_table", lift.touches_table},
                 {"height_m", lift.height_m},
                 {"lift_m", lift.lift_m},
                 {"slip_m", lift.slip_m},
                 {"force_left_n", lift.force_left_n},
                 {"force_right_n", lift.force_right_n},
                 {"held_to_m", grip_watch.held_to_m()}};
  rec["trace"] = {{"cycles", static_cast<std::int64_t>(
                                 std::llround((world.clock().now_s() - t0) * cfg.control_rate_hz))},
                  {"sim_time_s", world.clock().now_s() - t0},
                  {"phases", phases},
                  {"min_tool_z_m", min_tool_z},
                  {"final_tool_pose", pose_json(rig.arm().T_base_tool())},
                  {"final_gripper_width_m", rig.gripper().state().width_m}};
  watch.add_counts(rec["trace"]);
  if (!out.success && ctx.config.save_failure_frames)
    if (const std::string f = watch.save_decision_frame(ctx.frames_dir, job.index, attempt_in_job);
        !f.empty())
      rec["frame_file"] = f;
  if (what_if) rec["what_if"] = what_if_json(*ctx.what_if);
  const bool keep_evidence = ctx.evidence == EvidenceRecording::all ||
                             (ctx.evidence == EvidenceRecording::failed && !out.success);
  if (evidence && keep_evidence && !ctx.evidence_dir.empty()) {
    const std::string name =
        "job" + std::to_string(job.index) + "_" + std::to_string(attempt_in_job) + ".json";
    evidence->write(ctx.evidence_dir, name);
    rec["evidence_file"] = "evidence/" + name;
  }
  rec["timing"] = watch.timing_json(wall0);
  out.record = std::move(rec);
  return out;
}

}  // namespace

Scenario job_scenario(const Scenario& base, const ControllerVariant& controller) {
  Scenario s = base;
  for (auto& [kind, b] : s.roles)
    b.params = Params(clone_tree(b.params.node()), b.params.base_dir());
  RoleBinding& c = s.roles[PluginKind::controller];
  c.kind = PluginKind::controller;
  if (controller.plugin != c.plugin || controller.params) {
    c.plugin = controller.plugin;
    c.params = controller.params ? Params(clone_tree(controller.params), base.file.parent_path())
                                 : Params::empty("controllers." + controller.plugin);
  }
  return s;
}

namespace {

// The job's world and robot, checked: a simulated world holding the protocol's robot.
std::pair<PhysicsWorld*, std::shared_ptr<RobotMultiBody>> job_world(const JobContext& ctx,
                                                                    Rig& rig) {
  const GraspProtocolConfig& cfg = ctx.config;
  auto* world = dynamic_cast<PhysicsWorld*>(rig.world());
  if (world == nullptr)
    throw ConfigError(ctx.scenario.file.string() + ": protocol '" + protocol_name(cfg.kind) +
                      "' needs a simulated world (world: sim_world)");
  auto robot = world->robot(cfg.robot);
  if (!robot)
    throw ConfigError(ctx.scenario.file.string() + ": no robot '" + cfg.robot +
                      "' in the world (the arm must be sim_arm; protocol.robot names it)");
  return {world, std::move(robot)};
}

}  // namespace

void check_grasp_job_setup(const JobContext& ctx, const GraspJob& job) {
  const Scenario scenario = job_scenario(ctx.scenario, ctx.config.controllers[job.controller]);
  Rig rig(scenario, ctx.registry, job.attempt_seed);
  const auto [world, robot] = job_world(ctx, rig);
  (void)hand_parts(ctx.scenario, *world, ctx.config.robot, *robot);
}

std::vector<Json> run_grasp_job(const JobContext& ctx, const GraspJob& job) {
  const GraspProtocolConfig& cfg = ctx.config;
  const auto wall0 = SteadyTime::now();
  const Scenario scenario = job_scenario(ctx.scenario, cfg.controllers[job.controller]);
  Rig rig(scenario, ctx.registry, job.attempt_seed);
  const auto [world, robot] = job_world(ctx, rig);
  const HandParts hand = hand_parts(ctx.scenario, *world, cfg.robot, *robot);
  world->remove_all_objects();
  std::vector<ObjectSpec> specs;
  for (std::size_t i : job.objects) specs.push_back(cfg.objects[i]);
  drop_objects(*world, specs, job.placement_seed);
  const double setup_s = seconds_since(wall0);
  const Eigen::Isometry3d T_start = rig.arm().T_base_tool();

  std::vector<Json> records;
  int failures_in_row = 0;
  std::string stop_reason;
  for (int k = 0;; ++k) {
    AttemptState a = run_attempt(ctx, job, rig, *world, *robot, hand, k);
    records.push_back(std::move(a.record));
    if (!cfg.clutter() || (ctx.stop_after_what_if && k >= ctx.what_if_attempt)) break;
    if (a.success && a.lifted_id >= 0) {
      world->remove_object(a.lifted_id);
      failures_in_row = 0;
    } else {
      ++failures_in_row;
    }
    int in_workspace = 0;
    for (const SimObject& o : world->objects())
      if (world->workspace().contains(o.T_base_object.translation().head<2>(), 0.02) &&
          o.T_base_object.translation().z() > world->table_top_z_m() - 0.05)
        ++in_workspace;
    if (world->objects().empty()) {
      stop_reason = "all objects grasped";
    } else if (in_workspace == 0) {
      stop_reason = "the rest lie outside the workspace";
    } else if (failures_in_row >= cfg.max_failures_in_row) {
      stop_reason = std::to_string(failures_in_row) + " failures in a row";
    } else if (k + 1 >= cfg.max_clutter_attempts) {
      stop_reason = "attempt limit of the run";
    }
    if (!stop_reason.empty()) break;
    return_to_start(rig, *world, T_start, 1.0 / cfg.control_rate_hz);
  }
  const double total_s = seconds_since(wall0);
  add_job_head(records, cfg, ctx.scenario.name, job, stop_reason);
  for (Json& r : records) {
    r["timing"]["job_setup_wall_s"] = setup_s;
    r["timing"]["job_wall_s"] = total_s;
  }
  return records;
}

}  // namespace ggtwin::sim
