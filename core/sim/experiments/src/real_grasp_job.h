// One job of a grasp experiment on a real rig (a scenario without a world): the
// operator places the object and confirms, the attempt runs on the wall clock, the
// gripper tells whether it holds something (its width after the lift against its
// closed-empty width) and, with --operator, the operator says what happened; the
// record has the twin's keys, so `ggtwin compare` pairs it with a twin attempt.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "ggtwin/operator_console.h"
#include "ggtwin/rig.h"
#include "grasp_protocol_config.h"

namespace ggtwin::sim {

// What a gripper reads beyond its closed-empty width to count as holding something.
inline constexpr double kHeldWidthMargin_m = 0.004;

struct RealJobContext {
  const GraspProtocolConfig& config;
  const std::string& scenario_name;
  Rig& rig;  // built once per controller: the hardware is opened once
  OperatorConsole& console;
  bool ask_outcome = false;          // --operator
  std::filesystem::path frames_dir;  // every decision frame goes here; empty: none kept
  Eigen::Isometry3d T_start = Eigen::Isometry3d::Identity();  // where each attempt begins
  double closed_empty_width_m = 0.0;                          // measured at the start of the run
};

// Closes the empty gripper until its width settles (or `timeout_s`) and returns it,
// then opens it again.
double measure_closed_empty_width(Rig& rig, double control_rate_hz, double timeout_s = 6.0);

// Drives the tool back to T_start through the scenario's safety limits, fingers open.
// Throws PluginError naming the distance left where it does not get there in time.
void return_real_arm_to_start(Rig& rig, const Eigen::Isometry3d& T_start, double control_rate_hz,
                              double timeout_s = 20.0);

// The job's records (one attempt); the arm stays where the attempt left it.
std::vector<nlohmann::json> run_real_grasp_job(const RealJobContext& context, const GraspJob& job);

// After the attempt's record is safe in trials.jsonl: the object taken from the
// fingers (where the gripper holds something), and the arm back at the start.
void clear_real_attempt(const RealJobContext& context, const nlohmann::json& record);

}  // namespace ggtwin::sim
