// One physical grasp attempt for labelling: a free-floating KG-2 (no arm, so labels do
// not depend on the arm's reach) built from the URDF's gripper boxes. The palm and
// camera housing are one kinematic body moved along a scripted path; each finger pad is
// a dynamic box on a slider joint to the palm, closed by a velocity motor with the
// gripper's force limit, so a finger stalls on an object at that force.
// Script: start pregrasp_height_m above the grasp pose, descend, close, lift, shake
// along both horizontal axes, hold, then the world's lift test judges the outcome.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "ggtwin/gripper_geometry.h"
#include "ggtwin/sim/bullet_world.h"
#include "ggtwin/sim/grasp_collision.h"
#include "ggtwin/sim/lift_test.h"

namespace ggtwin::sim::datagen {

struct TrialOptions {
  double pregrasp_height_m = 0.06;
  double approach_s = 0.2;
  double finger_speed_mps = 0.1;                     // each finger, while closing
  double force_limit_n = kKg2Geometry.grip_force_n;  // the hand's grip (--grip-force-n)
  double close_extra_s = 0.1;                        // after the fingers could have met
  double lift_m = 0.12;
  double lift_s = 0.45;
  double shake_amplitude_m = 0.01;  // one sine period per horizontal axis:
  double shake_hz = 4.0;            //   peak acceleration A (2 pi f)^2 = 6.3 m/s^2
  double hold_s = 0.2;
  double finger_mass_kg = 0.05;
  double finger_friction = 1.0;
  // Pad torsional friction (m), as sim_gripper's: without it a cylinder held squarely
  // swings out of two point contacts (a marker was held in 11 of 27 grasps, with it 24).
  double finger_spinning_friction_m = 0.005;
  LiftTestOptions lift_test;
};

struct TrialResult {
  bool success = false;
  // "held"; "no contact" (the closed fingers touch no object), "one finger" (only one
  // touches it), "dropped" (gripped, then lost), "slipped" (kept but moved in the
  // fingers more than the lift test allows), "not lifted" (still on the table).
  std::string outcome;
  std::string object_name;
  double sim_s = 0.0;  // simulated time the trial took
};

// Runs the attempt in `world` (its objects at rest) with the fingers at opening_m, the
// gripper boxes `boxes` (GraspCollisionChecker::gripper_boxes(opening_m)) and the tool
// at T_base_tool (tool z along the approach). Leaves the gripper out of the world after.
TrialResult run_grasp_trial(BulletWorld& world, const std::vector<GripperBox>& boxes,
                            const Eigen::Isometry3d& T_base_tool, double opening_m,
                            const TrialOptions& options = {});

}  // namespace ggtwin::sim::datagen
