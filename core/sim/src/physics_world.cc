#include "ggtwin/sim/physics_world.h"

#include <cmath>

namespace ggtwin::sim {

PhysicsWorld::~PhysicsWorld() = default;  // key function: one typeinfo, in ggtwin_sim

bool Workspace::contains(const Eigen::Vector2d& xy_m, double margin_m) const {
  const Eigen::Vector2d d = (xy_m - center_xy_m).cwiseAbs();
  return d.x() <= 0.5 * size_xy_m.x() + margin_m && d.y() <= 0.5 * size_xy_m.y() + margin_m;
}

}  // namespace ggtwin::sim
