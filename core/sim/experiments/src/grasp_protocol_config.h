// The grasp-experiment protocols' settings (scenario `protocol:` map) and their plan:
// the list of jobs (one attempt, or one clutter run) a run consists of.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ggtwin/control_loop.h"
#include "ggtwin/params.h"
#include "ggtwin/protocol.h"
#include "ggtwin/sim/grasp_experiment.h"
#include "ggtwin/sim/kinematic_error.h"
#include "ggtwin/sim/object_spec.h"

namespace ggtwin::sim {

enum class GraspProtocolKind { static_objects, dynamic, clutter, dynamic_clutter, kinematic_error };
const char* protocol_name(GraspProtocolKind kind);

struct ControllerVariant {
  std::string plugin;   // also the record's "controller"
  ParamNodePtr params;  // null: the plugin's defaults (or the scenario's controller map)
};

struct GraspProtocolConfig {
  GraspProtocolKind kind = GraspProtocolKind::static_objects;
  std::vector<ObjectSpec> objects;         // the set, after --objects
  std::vector<std::string> object_set_of;  // each object's set, parallel to objects
  std::vector<std::string> object_sets;
  std::int64_t trials = 10;  // per object, sigma and controller; runs for clutter
  std::vector<ControllerVariant> controllers;
  std::vector<double> sigmas{0.0};
  // kinematic_error: what the controller is told of the tool's pose (control_loop.h).
  PoseFeedback pose_feedback = PoseFeedback::measured;
  double control_rate_hz = 100.0;
  double max_attempt_s = 20.0;  // simulated
  double lift_hold_s = 0.5;
  double pregrasp_check_height_m = 0.17;  // FCL approach check, for failure hints
  std::string robot = "mico";
  bool moves = false;  // dynamic variants
  MovementOptions movement;
  int max_failures_in_row = 3;   // clutter
  int max_clutter_attempts = 0;  // 0: 2 x objects + 5
  bool save_failure_frames = true;
  [[nodiscard]] bool clutter() const {
    return kind == GraspProtocolKind::clutter || kind == GraspProtocolKind::dynamic_clutter;
  }
};

// Reads the protocol map; `options` may narrow objects and trials. The scenario's own
// controller is the single variant unless `controllers:` lists several.
GraspProtocolConfig read_grasp_protocol_config(GraspProtocolKind kind, const Params& params,
                                               const Scenario& scenario, const RunOptions& options);

struct GraspJob {
  std::int64_t index = 0;
  std::size_t controller = 0;  // into config.controllers
  double sigma = 0.0;
  std::vector<std::size_t> objects;  // into config.objects (all of them for clutter)
  std::string object_label;          // the object's name, or "clutter"
  std::int64_t trial = 0;            // attempt per object, or clutter run
  std::uint64_t placement_seed = 0;  // shared by every controller and sigma: paired trials
  std::uint64_t error_seed = 0;      // kinematic error, shared by the controllers
  std::uint64_t attempt_seed = 0;    // plugins' and controller's randomness
};

// Jobs in a fixed order: controller, sigma, object, trial. Seeds from (seed, object,
// trial[, sigma][, controller]) only, so narrowing the set keeps each attempt's draw.
std::vector<GraspJob> plan_grasp_jobs(const GraspProtocolConfig& config, std::uint64_t seed);

}  // namespace ggtwin::sim
