// Collision checks of a planned grasp before it is executed (FCL): the gripper's palm,
// fingers and camera housing (boxes of the robot's URDF, fingers at the grasp opening)
// against the objects (the world's SimObject bodies, or ObjectSpecs at a pose) and,
// optionally, the table. Checks a grasp pose, and its straight approach along the tool
// z axis from a pre-grasp height, reporting the first colliding part. FCL types stay
// in the .cc file.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "ggtwin/sim/object_spec.h"
#include "ggtwin/sim/physics_world.h"
#include "ggtwin/sim/robot_model.h"

class btCollisionShape;

namespace ggtwin::sim {

// The links and joints that make up the gripper in a RobotModel.
struct GripperLinks {
  std::string tool_link = "tool_frame";
  // The palm: the collisions of the tool link and of the links fixed between it and
  // this one, the hand's root (empty: the tool link's alone).
  std::string palm_root_link;
  std::string left_finger_joint = "finger_joint_1";
  std::string right_finger_joint = "finger_joint_2";
  // The links carrying the pads; empty: each finger joint's child link.
  std::string left_pad_link;
  std::string right_pad_link;
  std::string camera_link = "camera_optical_frame";  // "" for none
};

// One shape of the gripper in the tool frame: a box, or a cylinder along the shape
// frame's z or a sphere, each given by its bounding box.
struct GripperBox {
  enum class Shape { box, cylinder, sphere };
  std::string part;  // "finger_left", "finger_right", "palm", "camera"
  Eigen::Isometry3d T_tool_box = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // full edges of the (bounding) box
  Shape shape = Shape::box;
};

struct GraspCollision {
  bool collides = false;
  std::string part;         // the first colliding gripper part (fingers before palm)
  int object_id = -1;       // its obstacle's id (-1: the table)
  std::string object_name;  // the obstacle's name ("table" for the table)
  // Approach sweeps: how far the tool had travelled from the pre-grasp pose at the
  // first colliding sample, and how far it still was from the grasp pose (0, 0 for a
  // pose check or a free sweep).
  double travelled_m = 0.0;
  double remaining_m = 0.0;
};

class GraspCollisionChecker {
 public:
  // The gripper's boxes from `model` (every collision box of the palm's links, the pads
  // and the camera link; a non-box gripper shape, or a palm root that is not fixed
  // above the tool link, is an InputError).
  explicit GraspCollisionChecker(const RobotModel& model, const GripperLinks& links = {});
  ~GraspCollisionChecker();
  GraspCollisionChecker(GraspCollisionChecker&&) noexcept;
  GraspCollisionChecker& operator=(GraspCollisionChecker&&) noexcept;

  // Gripper boxes at `opening_m` (each finger where its half-opening is opening / 2:
  // a sliding finger along its joint, a linkage finger by the model's kinematics).
  [[nodiscard]] std::vector<GripperBox> gripper_boxes(double opening_m) const;

  // --- obstacles ---
  void clear_obstacles();
  // Every object of `world` at its current pose (its Bullet shape), and the table.
  void add_world(const PhysicsWorld& world, bool include_table = true);
  // A Bullet shape (box, sphere, cylinder, capsule, convex hull, compounds of these) at
  // T_base_shape; anything else is an InputError.
  void add_shape(int id, const std::string& name, const btCollisionShape& shape,
                 const Eigen::Isometry3d& T_base_shape);
  // An object described by a manifest entry, placed at T_base_object.
  void add_object(int id, const ObjectSpec& spec, const Eigen::Isometry3d& T_base_object);
  // An axis-aligned table top at z = top_z_m (a slab below it).
  void add_table(double top_z_m, const Eigen::Vector2d& center_xy_m = {0.45, 0.0},
                 const Eigen::Vector2d& size_xy_m = {1.0, 1.0});
  [[nodiscard]] int obstacle_count() const;

  // --- checks ---
  // The gripper at T_base_tool with the fingers at opening_m.
  [[nodiscard]] GraspCollision check_pose(const Eigen::Isometry3d& T_base_tool,
                                          double opening_m) const;
  // The straight approach from T_base_tool moved pregrasp_height_m back along the
  // tool's -z down to T_base_tool, sampled every step_m (and at the grasp pose).
  [[nodiscard]] GraspCollision check_approach(const Eigen::Isometry3d& T_base_tool,
                                              double opening_m, double pregrasp_height_m,
                                              double step_m = 0.002) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ggtwin::sim
