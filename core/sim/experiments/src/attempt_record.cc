#include "attempt_record.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ggtwin/npy.h"

namespace ggtwin::sim {

using Json = nlohmann::json;

double seconds_since(SteadyTime::time_point t0) {
  return std::chrono::duration<double>(SteadyTime::now() - t0).count();
}

Json pose_json(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation();
  const Eigen::Quaterniond q(T.linear());
  return {{"xyz_m", {p.x(), p.y(), p.z()}}, {"quat_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

Json vec_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

Json detector_check_json(const Detection& d, const ImageGrasp& target_px) {
  if (d.checks.size() != d.image_grasps.size() || d.checks.empty()) return nullptr;
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  int fitting = 0;
  for (std::size_t i = 0; i < d.image_grasps.size(); ++i) {
    const double du = d.image_grasps[i].u_px - target_px.u_px;
    const double dv = d.image_grasps[i].v_px - target_px.v_px;
    if (du * du + dv * dv < best_d2) {
      best_d2 = du * du + dv * dv;
      best = i;
    }
    fitting += d.checks[i].verdict == GraspVerdict::fits;
  }
  const GraspCheck& c = d.checks[best];
  // JSON has no NaN or infinity: null for not measured, for nothing under a finger.
  const auto finite = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  return {{"check", to_string(c.verdict)},
          {"object_extent_m", finite(c.object_extent_m)},
          {"finger_excess_m", finite(c.finger_excess_m)},
          {"finger_grip_m", finite(c.finger_grip_m)},
          {"candidate", best},
          {"distance_px", std::sqrt(best_d2)},
          {"candidates", d.image_grasps.size()},
          {"candidates_fit", fitting}};
}

void DecisionWatch::observe(const CycleReport& r) {
  if (r.new_frame) {
    ++frames;
    last_frame = r.frame;
  }
  if (!r.detection_error.empty()) ++unusable;
  if (r.detection) {
    ++detections;
    for (const auto& [name, ms] : r.detection->stage_ms) {
      if (name == "total")
        detect_ms += ms;
      else
        detect_stage_ms[name] += ms;
    }
    if (r.command.target_px) {
      decision_frame = r.frame;
      decision_px = r.command.target_px;
      decision_check = detector_check_json(*r.detection, *r.command.target_px);
    }
  }
  if (r.command.target) target = r.command.target;
}

Json DecisionWatch::grasp_json(double t0_s) const {
  if (!target) return nullptr;
  Json g = {{"position_m", vec_json(target->position_m)},
            {"angle_rad", target->angle_rad},
            {"width_m", target->width_m},
            {"quality", target->quality}};
  if (decision_px)
    g["pixel"] = {{"u_px", decision_px->u_px},
                  {"v_px", decision_px->v_px},
                  {"angle_rad", decision_px->angle_rad},
                  {"width_px", decision_px->width_px}};
  if (decision_frame) {
    g["frame_T_base_camera"] = pose_json(decision_frame->T_base_camera);
    g["frame_time_s"] = decision_frame->stamp_s - t0_s;
    if (decision_px) {
      const DepthImage& d = decision_frame->image;
      const int u = static_cast<int>(decision_px->u_px), v = static_cast<int>(decision_px->v_px);
      if (u >= 0 && v >= 0 && u < d.width && v < d.height) {
        const float z = d.at(v, u);
        g["frame_depth_at_pixel_m"] = std::isfinite(z) ? Json(z) : Json(nullptr);
      }
    }
  }
  if (!decision_check.is_null()) g["detector_check"] = decision_check;
  return g;
}

void DecisionWatch::add_counts(Json& trace) const {
  trace["frames"] = frames;
  trace["detections"] = detections;
  trace["unusable_frames"] = unusable;
}

Json DecisionWatch::timing_json(SteadyTime::time_point wall0) const {
  return {{"attempt_wall_s", seconds_since(wall0)},
          {"detect_ms_total", detect_ms},
          {"detect_ms_by_stage", detect_stage_ms}};
}

std::string DecisionWatch::save_decision_frame(const std::filesystem::path& frames_dir,
                                               std::int64_t job, int attempt_in_job) const {
  if (!decision_frame || frames_dir.empty()) return {};
  const std::string name =
      "job" + std::to_string(job) + "_" + std::to_string(attempt_in_job) + ".npy";
  const DepthImage& d = decision_frame->image;
  write_npy(frames_dir / name, {d.height, d.width}, d.depth_m.data());
  return "frames/" + name;
}

void add_job_head(std::vector<Json>& records, const GraspProtocolConfig& cfg,
                  const std::string& scenario_name, const GraspJob& job,
                  const std::string& stop_reason) {
  // The set of the job's objects ("a+b" where a clutter pile mixes sets).
  std::vector<std::string> sets;
  for (std::size_t o : job.objects)
    if (std::find(sets.begin(), sets.end(), cfg.object_set_of[o]) == sets.end())
      sets.push_back(cfg.object_set_of[o]);
  std::string object_set;
  for (const std::string& s : sets) object_set += (object_set.empty() ? "" : "+") + s;
  for (std::size_t i = 0; i < records.size(); ++i) {
    Json head = {{"job", job.index},
                 {"job_lines", records.size()},
                 {"protocol", protocol_name(cfg.kind)},
                 {"scenario", scenario_name},
                 {"object", job.object_label},
                 {"controller", cfg.controllers[job.controller].plugin},
                 {"sigma", job.sigma},
                 {"attempt", cfg.clutter() ? static_cast<std::int64_t>(i) : job.trial},
                 {"seed", job.attempt_seed}};
    head["object_set"] = object_set;
    if (cfg.clutter()) {
      head["run"] = job.trial;
      if (i + 1 == records.size()) head["run_end"] = stop_reason;
    }
    records[i].merge_patch(head);
  }
}

}  // namespace ggtwin::sim
