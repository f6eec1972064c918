#include "ggtwin/sim/physics_world.h"

#include <cmath>
#include <utility>

#include "ggtwin/error.h"

namespace ggtwin::sim {

PhysicsWorld::~PhysicsWorld() = default;  // key function: one typeinfo, in ggtwin_sim_physics

bool Workspace::contains(const Eigen::Vector2d& xy_m, double margin_m) const {
  const Eigen::Vector2d d = (xy_m - center_xy_m).cwiseAbs();
  return d.x() <= 0.5 * size_xy_m.x() + margin_m && d.y() <= 0.5 * size_xy_m.y() + margin_m;
}

std::shared_ptr<RobotMultiBody> PhysicsWorld::spawn_robot(const std::string& name, RobotModel model,
                                                          const RobotSpawnOptions& options) {
  if (robots_.count(name) != 0)
    throw InputError("a robot named '" + name + "' is already spawned in this world");
  auto robot = std::make_shared<RobotMultiBody>(std::move(model), dynamics(), options);
  robots_.emplace(name, robot);
  return robot;
}

std::shared_ptr<RobotMultiBody> PhysicsWorld::robot(const std::string& name) const {
  const auto it = robots_.find(name);
  return it == robots_.end() ? nullptr : it->second;
}

std::vector<std::string> PhysicsWorld::robot_names() const {
  std::vector<std::string> out;
  for (const auto& [name, robot] : robots_) out.push_back(name);
  return out;
}

void PhysicsWorld::remove_robot(const std::string& name) {
  robots_.erase(name);
  hands_.erase(name);
}

void PhysicsWorld::remove_all_robots() {
  robots_.clear();
  hands_.clear();
}

void PhysicsWorld::set_robot_hand(const std::string& name, RobotHand hand) {
  hands_[name] = std::move(hand);
}

const RobotHand* PhysicsWorld::robot_hand(const std::string& name) const {
  const auto it = hands_.find(name);
  return it == hands_.end() ? nullptr : &it->second;
}

FingerBodies finger_bodies(const RobotMultiBody& robot, const std::string& left_link,
                           const std::string& right_link) {
  FingerBodies out;
  for (const auto* link_name : {&left_link, &right_link}) {
    const btCollisionObject* c = robot.collider(robot.model().link_index(*link_name));
    if (c == nullptr)
      throw InputError("robot '" + robot.model().name() + "': finger link '" + *link_name +
                       "' has no collision shape");
    (link_name == &left_link ? out.left : out.right).push_back(c);
  }
  return out;
}

}  // namespace ggtwin::sim
