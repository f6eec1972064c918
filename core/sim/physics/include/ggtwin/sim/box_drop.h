// "Shaken in a box and emptied" (paper Sec. V-B): the box-drop placement of objects, on
// any PhysicsWorld through its interface (add_object, perturb_object, step, settle, the
// workspace fence). BulletWorld's `placement: drop` and the protocols' and datagen's
// drops are this.
#pragma once

#include <cstdint>
#include <vector>

#include "ggtwin/sim/object_spec.h"
#include "ggtwin/sim/physics_world.h"

namespace ggtwin::sim {

struct BoxDropOptions {
  double drop_height_m = 0.03;   // release height of a dropped object's lowest point
  double drop_interval_s = 0.2;  // simulated time between two releases
  double settle_max_s = 4.0;     // longest wait for a drop to come to rest, per stage
  double fence_height_m = 0.20;
};

// Drops `specs` one after another from random poses above the workspace (random with
// `seed` only), lets them settle inside a temporary fence around the workspace, removes
// the fence and settles again; what rolled out of the workspace is set down in it again.
// Advances simulated time (and calls participants). Returns the new ids.
std::vector<int> drop_objects(PhysicsWorld& world, const std::vector<ObjectSpec>& specs,
                              std::uint64_t seed, const BoxDropOptions& options = {});

}  // namespace ggtwin::sim
