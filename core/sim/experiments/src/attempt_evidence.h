// What the physics did during one attempt, cycle by cycle, for `ggtwin analyze`: the
// fingers' contacts (normal force, points, which object, the table), the object the
// grasp is aimed at (pose, tilt, speed, slip in the fingers once lifting), the tool
// and its command, the gripper, the target, and the solver's deepest penetration.
// Read-only on the world: recording changes no trial.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "attempt_replay.h"
#include "ggtwin/controller.h"
#include "ggtwin/gripper.h"
#include "ggtwin/sim/physics_world.h"

namespace ggtwin::sim {

// What lies between the fingers where they will close: vertical rays over the
// rectangle the pads sweep (the opening along the grasp's axis by the finger's width
// across it), and the nearest object around it where none is under it.
struct GraspSite {
  double opening_m = 0.0;       // the rectangle probed: the opening the fingers descend at
  double finger_width_m = 0.0;  // by the fingers' width
  int rays = 0;
  std::map<std::string, int> hits_by_object;  // rays that meet each object first
  std::string object;                         // the object most rays meet ("" none)
  double object_fraction = 0.0;               // its share of the rays
  double across_extent_m = 0.0;    // its extent across the axis (the fingers' width direction)
  double along_extent_m = 0.0;     // and along it (what the fingers must span)
  double along_offset_m = 0.0;     // centre of its hits from the grasp centre, along the axis
  double nearest_object_m = -1.0;  // horizontal distance to the nearest object point (-1: none)
  std::string nearest_object;
};

GraspSite probe_grasp_site(const PhysicsWorld& world, const Eigen::Vector3d& centre_m,
                           double angle_rad, double opening_m, double finger_width_m);
nlohmann::json to_json(const GraspSite& site);

class AttemptEvidence {
 public:
  AttemptEvidence(const PhysicsWorld& world, const FingerBodies& fingers, double t0_s);
  // After each control cycle (and each hold cycle) of the attempt.
  void sample(const PhysicsWorld& world, const Eigen::Isometry3d& T_base_tool,
              const GripperState& gripper, const ControlCommand& command,
              const std::optional<WorldGrasp>& target);
  // The scene for the 3-D replay, after each sample() (attempt_replay.h).
  void sample_scene(const Eigen::Isometry3d& T_base_camera) { replay_.sample(T_base_camera); }
  // A depth frame the detector was given, for the replay.
  void sample_frame(const PhysicsWorld& world, const DepthFrame& frame,
                    const Detection* detection) {
    replay_.frame(world.clock().now_s() - t0_s_, frame, detection);
  }
  // The lift has begun: slip is measured in the left finger's frame from here.
  void start_lift(const PhysicsWorld& world);
  // Writes EVIDENCE_DIR/NAME, and each of the scene's meshes the run's store lacks
  // (ggtwin/sim/evidence_meshes.h).
  void write(const std::filesystem::path& evidence_dir, const std::string& name) const;

 private:
  struct Series;
  const FingerBodies& fingers_;
  double t0_s_;
  std::map<int, Eigen::Isometry3d> start_poses_;  // every object at the attempt's start
  std::map<int, Eigen::Isometry3d> T_finger_object_at_lift_;
  nlohmann::json objects_;
  double finger_friction_ = 0.0;
  nlohmann::json solver_;
  nlohmann::json columns_;
  std::vector<nlohmann::json> stages_;
  AttemptStage last_stage_ = AttemptStage::done;
  int cycles_ = 0;
  AttemptReplay replay_;
};

}  // namespace ggtwin::sim
