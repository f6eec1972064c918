// The parts of a trial record that twin and real attempts share: what the detector
// decided on (the frame, the candidate the controller tracked, the detector's checks),
// counted per attempt from the control loop's reports, and the record's head (job,
// protocol, object, controller, sigma, attempt) that pairs attempts across runs.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "ggtwin/control_loop.h"
#include "grasp_protocol_config.h"

namespace ggtwin::sim {

using SteadyTime = std::chrono::steady_clock;
double seconds_since(SteadyTime::time_point t0);

nlohmann::json pose_json(const Eigen::Isometry3d& T);
nlohmann::json vec_json(const Eigen::Vector3d& v);

// What the detector's checks said of the candidate nearest the controller's target in
// the frame it decided on, and how many candidates fit; null where nothing is checked.
nlohmann::json detector_check_json(const Detection& d, const ImageGrasp& target_px);

// Frames, detections and the decision of one attempt, fed each cycle's report.
struct DecisionWatch {
  int frames = 0, detections = 0, unusable = 0;
  double detect_ms = 0.0;
  std::map<std::string, double> detect_stage_ms;  // summed over the attempt's detections
  std::optional<DepthFrame> last_frame;
  std::optional<DepthFrame> decision_frame;  // the frame the tracked candidate came from
  std::optional<ImageGrasp> decision_px;
  nlohmann::json decision_check;
  std::optional<WorldGrasp> target;

  void observe(const CycleReport& r);
  // The record's "grasp" (null without a target); times from the attempt's start t0_s.
  [[nodiscard]] nlohmann::json grasp_json(double t0_s) const;
  // The record's frame/detection counts, for its "trace".
  void add_counts(nlohmann::json& trace) const;
  // The record's "timing" of the attempt.
  [[nodiscard]] nlohmann::json timing_json(SteadyTime::time_point wall0) const;
  // Writes the decision frame to DIR/<job J>_<K>.npy and returns "frames/<name>",
  // or "" where there is no frame or no folder.
  std::string save_decision_frame(const std::filesystem::path& frames_dir, std::int64_t job,
                                  int attempt_in_job) const;
};

// The head every record of a job carries: job, job_lines, protocol, scenario, object,
// object_set, controller, sigma, attempt (the trial, or the attempt in a clutter run)
// and seed; clutter runs add run and, on their last attempt, run_end.
void add_job_head(std::vector<nlohmann::json>& records, const GraspProtocolConfig& config,
                  const std::string& scenario_name, const GraspJob& job,
                  const std::string& stop_reason);

}  // namespace ggtwin::sim
