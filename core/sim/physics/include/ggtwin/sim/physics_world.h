// Role "world" in simulation: one Bullet multibody world shared by the sim camera, arm
// and gripper plugins (they reach it through PluginContext::world and dynamic_cast).
// Bullet types appear here on purpose: only sim plugins include this header, and they
// link ggtwin::sim, which brings Bullet.
//
// Frames and units: one world frame "base" (the robot base), z up, metres, seconds,
// kilograms, newtons. The table top is the plane z = table_top_z_m(); objects lie in
// the workspace rectangle workspace() on it. Step order (World::step): every
// participant's callback (motor targets, kinematic bodies), then one Bullet step of
// step_s(), then the clock advances. Single-threaded; same seed and same calls ->
// same state bit for bit.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ggtwin/sim/object_spec.h"
#include "ggtwin/sim/robot_multibody.h"
#include "ggtwin/world.h"

class btCollisionObject;
class btMultiBodyDynamicsWorld;

namespace ggtwin::sim {

// A rigid object in the world, as the camera and the lift test see it.
struct SimObject {
  int id = -1;
  std::string name;  // manifest name, e.g. "mug"
  Eigen::Isometry3d T_base_object = Eigen::Isometry3d::Identity();
  // Black/reflective: the fraction of the surface's pixels that return no depth.
  double no_return_fraction = 0.0;
  // Per child of the body's compound shape, where the parts differ (empty when every
  // part is as no_return_fraction says).
  std::vector<double> part_no_return_fraction;
  const btCollisionObject* body = nullptr;  // its Bullet body (a btRigidBody)
  double bounding_radius_m = 0.0;           // of its shape, about the object origin
};

// The rectangle objects are placed in, on the table top (base frame, metres).
struct Workspace {
  Eigen::Vector2d center_xy_m{0.45, 0.0};
  Eigen::Vector2d size_xy_m{0.25, 0.30};  // paper Sec. V: about 250 x 300 mm
  [[nodiscard]] bool contains(const Eigen::Vector2d& xy_m, double margin_m = 0.0) const;
};

// The Bullet bodies of the gripper's two fingers (finger links, pads, tips). Either
// list may hold several colliders (e.g. a btMultiBodyLinkCollider per phalanx).
struct FingerBodies {
  std::vector<const btCollisionObject*> left;
  std::vector<const btCollisionObject*> right;
};

// The fingers of a robot's hand, as the gripper plugin that drives them registers them:
// the protocols' lift test (lift_test.h) and FCL check use the same joints (and links).
struct RobotHand {
  std::string left_finger_joint;
  std::string right_finger_joint;
  std::string left_pad_link;  // the links carrying the pads; empty: each joint's child
  std::string right_pad_link;
  std::string tool_link = "tool_frame";  // the point between the fingertips
  // The hand's root link (where it is mounted): the links fixed between it and the tool
  // link carry the palm. Empty: the tool link's own shapes are the palm.
  std::string palm_root_link;
};

class PhysicsWorld : public World {
 public:
  ~PhysicsWorld() override;
  [[nodiscard]] virtual btMultiBodyDynamicsWorld& dynamics() = 0;

  // --- scene ---
  [[nodiscard]] virtual double table_top_z_m() const = 0;
  [[nodiscard]] virtual const Workspace& workspace() const = 0;
  // The static table body (contacts with it mean "on the table").
  [[nodiscard]] virtual const btCollisionObject* table_body() const = 0;

  // --- objects ---
  [[nodiscard]] virtual std::vector<SimObject> objects() const = 0;
  // The object `body` belongs to, or -1 (robot link, table, unknown).
  [[nodiscard]] virtual int object_id_of(const btCollisionObject* body) const = 0;
  // Adds an object at rest at T_base_object; returns its id (ids are never reused).
  // Throws InputError/ConfigError for a bad shape (missing mesh, empty hull).
  virtual int add_object(const ObjectSpec& spec, const Eigen::Isometry3d& T_base_object) = 0;
  virtual void remove_object(int id) = 0;
  virtual void remove_all_objects() = 0;
  // Moves object `id` by translation_m (base frame) and rotates it by `rotation` about
  // its own origin (axis in the base frame), and zeroes its velocity: the dynamic
  // protocols' perturbation. Unknown id -> InputError.
  virtual void perturb_object(int id, const Eigen::Vector3d& translation_m,
                              const Eigen::AngleAxisd& rotation) = 0;
  // Multiplies object `id`'s friction (sliding, rolling, spinning) by `factor`: a
  // replay's question whether more grip would have held. Unknown id -> InputError.
  virtual void scale_object_friction(int id, double factor) = 0;
  // Lowest and highest z of object `id`'s collision shapes (m, with their margins), from
  // its convex parts' support points. Unknown id -> InputError.
  [[nodiscard]] virtual Eigen::Vector2d object_z_range_m(int id) const = 0;
  // Steps until every object is at rest (speed < 5 mm/s, < 0.05 rad/s) or max_s passes;
  // returns whether it settled.
  virtual bool settle(double max_s) = 0;
  // A temporary fence: four static walls height_m tall on the table top just outside
  // the workspace (the box of the box drop, box_drop.h), until remove_fence().
  virtual void add_fence(double height_m) = 0;
  virtual void remove_fence() = 0;

  // A hash of every body's pose and velocity and every multibody's joint state, bit
  // for bit (determinism checks), FNV-1a over the raw floating-point bytes.
  [[nodiscard]] virtual std::uint64_t state_hash() const = 0;

  // --- robots ---
  // The world owns the robots spawned into it, by name, and hands them to the plugins
  // that share one (the arm plugin spawns the Mico, the gripper plugin drives its
  // fingers). A robot holds references into the dynamics world: the world removes its
  // robots before it goes, and a plugin must let go of one before its world does.
  // A name already taken is an InputError naming it.
  std::shared_ptr<RobotMultiBody> spawn_robot(const std::string& name, RobotModel model,
                                              const RobotSpawnOptions& options = {});
  // The robot `name`, or null.
  [[nodiscard]] std::shared_ptr<RobotMultiBody> robot(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> robot_names() const;  // sorted
  // Forgets `name` (the robot leaves the world once nobody holds it); unknown: no-op.
  void remove_robot(const std::string& name);
  // The hand of robot `name` as its gripper plugin registered it, or null.
  void set_robot_hand(const std::string& name, RobotHand hand);
  [[nodiscard]] const RobotHand* robot_hand(const std::string& name) const;

 protected:
  // For the derived world's destructor, before its dynamics world goes.
  void remove_all_robots();

 private:
  std::map<std::string, std::shared_ptr<RobotMultiBody>> robots_;
  std::map<std::string, RobotHand> hands_;
};

// The Bullet colliders of a two-finger gripper's fingers (links `left_link` and
// `right_link` of `robot`), as the lift test wants them. An unknown link or a finger
// without collision shapes is an InputError.
FingerBodies finger_bodies(const RobotMultiBody& robot, const std::string& left_link = "finger_1",
                           const std::string& right_link = "finger_2");

}  // namespace ggtwin::sim
