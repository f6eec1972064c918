#include "ggtwin/sim/box_drop.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "ggtwin/error.h"

namespace ggtwin::sim {
namespace {

// Uniform in [0, 1) from the generator's bits alone (the same on every standard library).
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// An object of this drop: its body (for its pose) and its bounding radius.
struct Dropped {
  int id = -1;
  const btCollisionObject* body = nullptr;
  double radius_m = 0.0;
};

Dropped dropped(const PhysicsWorld& world, int id) {
  for (const SimObject& o : world.objects())
    if (o.id == id) return {id, o.body, o.bounding_radius_m};
  throw InputError("no object with id " + std::to_string(id));
}

// Where in the workspace to put an object of bounding radius r so that it overlaps
// `others` the least: best of 16 random spots in the workspace, the one where the
// footprints (circles) overlap those of `others` the least, so a box empties into a
// spread, not a tower.
Eigen::Vector2d least_crowded_spot(const Workspace& w, double r, const std::vector<Dropped>& others,
                                   std::mt19937_64& rng) {
  const Eigen::Vector2d half_range_m =
      (0.5 * w.size_xy_m - Eigen::Vector2d::Constant(0.6 * r)).cwiseMax(0.0);
  Eigen::Vector2d best_xy = w.center_xy_m;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 16; ++k) {
    const double ux = uniform01(rng), uy = uniform01(rng);
    const Eigen::Vector2d c(w.center_xy_m.x() + (2 * ux - 1) * half_range_m.x(),
                            w.center_xy_m.y() + (2 * uy - 1) * half_range_m.y());
    double overlap = 0.0;
    for (const Dropped& b : others) {
      const btVector3 o = b.body->getWorldTransform().getOrigin();
      const double d = (c - Eigen::Vector2d(o.x(), o.y())).norm();
      overlap += std::max(0.0, 0.6 * (r + b.radius_m) - d);
    }
    if (overlap < best) {
      best = overlap;
      best_xy = c;
    }
  }
  return best_xy;
}

}  // namespace

std::vector<int> drop_objects(PhysicsWorld& world, const std::vector<ObjectSpec>& specs,
                              std::uint64_t seed, const BoxDropOptions& options) {
  std::mt19937_64 rng(seed);
  std::vector<int> ids;
  std::vector<Dropped> placed;  // as ids
  world.add_fence(options.fence_height_m);
  const Workspace& w = world.workspace();
  const int steps_between =
      std::max(1, static_cast<int>(std::lround(options.drop_interval_s / world.step_s())));
  for (const ObjectSpec& spec : specs) {
    // Random orientation (Shoemake's uniform quaternion) and position over the box.
    const double u1 = uniform01(rng), u2 = uniform01(rng), u3 = uniform01(rng);
    const Eigen::Quaterniond q(
        std::sqrt(u1) * std::cos(2 * M_PI * u3), std::sqrt(1 - u1) * std::sin(2 * M_PI * u2),
        std::sqrt(1 - u1) * std::cos(2 * M_PI * u2), std::sqrt(u1) * std::sin(2 * M_PI * u3));
    const int id = world.add_object(spec, Eigen::Isometry3d::Identity());
    const Dropped d = dropped(world, id);
    const double r = d.radius_m;
    const Eigen::Vector2d xy = least_crowded_spot(w, r, placed, rng);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q.normalized().toRotationMatrix();
    T.translation() =
        Eigen::Vector3d(xy.x(), xy.y(), world.table_top_z_m() + options.drop_height_m + r);
    world.perturb_object(id, T.translation(), Eigen::AngleAxisd(T.linear()));
    ids.push_back(id);
    placed.push_back(d);
    for (int i = 0; i < steps_between; ++i) world.step();
  }
  world.settle(options.settle_max_s);
  world.remove_fence();
  world.settle(options.settle_max_s);
  // What rolled out of the workspace once the fence went is put back in it, as the
  // experimenter would (the paper empties the box into the workspace).
  for (int round = 0; round < 3; ++round) {
    bool moved = false;
    for (const Dropped& b : placed) {
      const btVector3 o = b.body->getWorldTransform().getOrigin();
      if (w.contains(Eigen::Vector2d(o.x(), o.y()), -0.01)) continue;
      // Set down as it lay (or fell off the table), turned about the vertical, where
      // the others leave most room and on whatever is under it there: released into
      // another body it is thrown out of it and sets the pile going again.
      std::vector<Dropped> others;
      for (const Dropped& other : placed)
        if (other.id != b.id) others.push_back(other);
      const Eigen::Vector2d xy = least_crowded_spot(w, b.radius_m, others, rng);
      const double yaw = 2 * M_PI * uniform01(rng);
      double floor_z_m = world.table_top_z_m();
      for (const Dropped& ob : others) {
        const btVector3 c = ob.body->getWorldTransform().getOrigin();
        if ((xy - Eigen::Vector2d(c.x(), c.y())).norm() < b.radius_m + ob.radius_m)
          floor_z_m = std::max(floor_z_m, world.object_z_range_m(ob.id).y());
      }
      const double dz_m = floor_z_m + 0.002 - world.object_z_range_m(b.id).x();
      world.perturb_object(b.id, Eigen::Vector3d(xy.x() - o.x(), xy.y() - o.y(), dz_m),
                           Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
      moved = true;
    }
    if (!moved) break;
    world.settle(options.settle_max_s);
  }
  return ids;
}

}  // namespace ggtwin::sim
