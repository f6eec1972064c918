// The robots spawned into a PhysicsWorld, by name: one RobotMultiBody per world and
// name, so that the arm plugin spawns the Mico and the gripper plugin (configured
// after it) drives the fingers of the same instance. Entries are shared: the robot
// lives until it is removed from the registry and the last plugin lets go of it, and
// must go before its world (BulletWorld::reset() refuses while robots are spawned).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ggtwin/sim/physics_world.h"
#include "ggtwin/sim/robot_multibody.h"

namespace ggtwin::sim {

class RobotRegistry {
 public:
  // Spawns `model` into `world` as `name`. A name already taken in that world is an
  // InputError naming it.
  static std::shared_ptr<RobotMultiBody> spawn(PhysicsWorld& world, const std::string& name,
                                               RobotModel model,
                                               const RobotSpawnOptions& options = {});
  // The robot `name` of `world`, or null.
  [[nodiscard]] static std::shared_ptr<RobotMultiBody> find(const PhysicsWorld& world,
                                                            const std::string& name);
  // The names spawned in `world`, sorted.
  [[nodiscard]] static std::vector<std::string> names(const PhysicsWorld& world);
  // Forgets `name` (the robot leaves the world once nobody holds it); unknown: no-op.
  static void remove(const PhysicsWorld& world, const std::string& name);
};

// The Bullet colliders of a two-finger gripper's fingers (links `left_link` and
// `right_link` of `robot`), as the lift test wants them. An unknown link or a finger
// without collision shapes is an InputError.
FingerBodies finger_bodies(const RobotMultiBody& robot, const std::string& left_link = "finger_1",
                           const std::string& right_link = "finger_2");

}  // namespace ggtwin::sim
