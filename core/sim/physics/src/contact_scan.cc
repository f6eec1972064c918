#include "ggtwin/sim/contact_scan.h"

#include <BulletCollision/BroadphaseCollision/btDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>

namespace ggtwin::sim {

void for_each_outside_contact(btDispatcher& dispatcher,
                              const std::vector<const btCollisionObject*>& ours,
                              const btMultiBody* skip,
                              const std::function<void(const OutsideContact&)>& visit) {
  auto member = [&ours](const btCollisionObject* o) {
    return std::find(ours.begin(), ours.end(), o) != ours.end();
  };
  auto skipped = [skip](const btCollisionObject* o) {
    if (skip == nullptr) return false;
    const auto* c = btMultiBodyLinkCollider::upcast(o);
    return c != nullptr && c->m_multiBody == skip;
  };
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(m);
    const bool a = member(pm->getBody0()), b = member(pm->getBody1());
    if (a == b) continue;  // both in the group, or neither
    OutsideContact c;
    c.ours = a ? pm->getBody0() : pm->getBody1();
    c.other = a ? pm->getBody1() : pm->getBody0();
    c.ours_is_body0 = a;
    if (skipped(c.other)) continue;
    for (int k = 0; k < pm->getNumContacts(); ++k) {
      c.point = &pm->getContactPoint(k);
      visit(c);
    }
  }
}

}  // namespace ggtwin::sim
