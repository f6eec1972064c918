#include "ggtwin/sim/robot_registry.h"

#include <map>
#include <mutex>
#include <utility>

#include "ggtwin/error.h"

namespace ggtwin::sim {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::pair<const PhysicsWorld*, std::string>, std::shared_ptr<RobotMultiBody>> robots;
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

std::shared_ptr<RobotMultiBody> RobotRegistry::spawn(PhysicsWorld& world, const std::string& name,
                                                     RobotModel model,
                                                     const RobotSpawnOptions& options) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  const auto key = std::make_pair(static_cast<const PhysicsWorld*>(&world), name);
  if (r.robots.count(key) != 0)
    throw InputError("a robot named '" + name + "' is already spawned in this world");
  auto robot = std::make_shared<RobotMultiBody>(std::move(model), world.dynamics(), options);
  r.robots.emplace(key, robot);
  return robot;
}

std::shared_ptr<RobotMultiBody> RobotRegistry::find(const PhysicsWorld& world,
                                                    const std::string& name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  const auto it = r.robots.find(std::make_pair(&world, name));
  return it == r.robots.end() ? nullptr : it->second;
}

std::vector<std::string> RobotRegistry::names(const PhysicsWorld& world) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<std::string> out;
  for (const auto& [key, robot] : r.robots)
    if (key.first == &world) out.push_back(key.second);
  return out;
}

void RobotRegistry::remove(const PhysicsWorld& world, const std::string& name) {
  std::shared_ptr<RobotMultiBody> last;  // destroyed outside the lock
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  const auto it = r.robots.find(std::make_pair(&world, name));
  if (it == r.robots.end()) return;
  last = std::move(it->second);
  r.robots.erase(it);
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
