// Contacts between a group of colliders and everything outside it, read from Bullet's
// persistent manifolds after a step. The gripper's touch sense, the arm's tool force
// and the lift test's judge all make this one scan.
#pragma once

#include <functional>
#include <vector>

class btCollisionObject;
class btDispatcher;
class btMultiBody;
class btManifoldPoint;

namespace ggtwin::sim {

struct OutsideContact {
  const btCollisionObject* ours = nullptr;   // a member of the group
  const btCollisionObject* other = nullptr;  // outside the group (and the skipped robot)
  const btManifoldPoint* point = nullptr;
  bool ours_is_body0 = false;  // Bullet's impulses act on body 0 along the normal
};

// Visits every contact point between a member of `ours` and a collider that is neither
// in `ours` nor a link of `skip` (null: skip none), whatever its distance.
void for_each_outside_contact(btDispatcher& dispatcher,
                              const std::vector<const btCollisionObject*>& ours,
                              const btMultiBody* skip,
                              const std::function<void(const OutsideContact&)>& visit);

}  // namespace ggtwin::sim
