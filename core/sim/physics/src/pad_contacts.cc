#include "ggtwin/sim/pad_contacts.h"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <string>
#include <vector>

#include "ggtwin/error.h"
#include "ggtwin/sim/contact_scan.h"
#include "ggtwin/sim/physics_world.h"

namespace ggtwin::sim {

PadContacts::PadContacts(PhysicsWorld& world, const RobotMultiBody& robot,
                         std::array<int, 2> pad_links, PadContactOptions options)
    : world_(&world), robot_(&robot), options_(options) {
  if (!(options_.contact_distance_m >= 0.0))
    throw InputError("pad contacts: contact_distance_m must not be negative");
  if (!(options_.breaking_m >= 0.0 && options_.breaking_m <= 0.02))
    throw InputError("pad contacts: breaking_m must be in [0, 0.02] m");
  for (int k = 0; k < 2; ++k) {
    pad_[static_cast<std::size_t>(k)] = robot.collider(pad_links[static_cast<std::size_t>(k)]);
    if (pad_[static_cast<std::size_t>(k)] == nullptr)
      throw InputError("pad contacts: link " +
                       std::to_string(pad_links[static_cast<std::size_t>(k)]) +
                       " of the robot has no collider");
  }
}

std::array<PadReading, 2> PadContacts::sense(double dt_s) {
  hold_contacts();
  std::array<PadReading, 2> r{};
  const std::vector<const btCollisionObject*> pads = {pad_[0], pad_[1]};
  for_each_outside_contact(
      *world_->dynamics().getDispatcher(), pads, &robot_->multibody(),
      [&](const OutsideContact& c) {
        if (c.point->getDistance() > static_cast<btScalar>(options_.contact_distance_m)) return;
        PadReading& p = r[c.ours == pad_[0] ? 0 : 1];
        p.contact = true;
        p.force_n += static_cast<double>(c.point->getAppliedImpulse()) / dt_s;
      });
  return r;
}

// Raises the breaking threshold of every manifold of a pad (Bullet sets it when a pair
// first overlaps; a threshold only ever widens here).
void PadContacts::hold_contacts() const {
  const auto threshold = static_cast<btScalar>(options_.breaking_m);
  btDispatcher& d = *world_->dynamics().getDispatcher();
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    const bool ours = pm->getBody0() == pad_[0] || pm->getBody0() == pad_[1] ||
                      pm->getBody1() == pad_[0] || pm->getBody1() == pad_[1];
    if (ours && pm->getContactBreakingThreshold() < threshold)
      pm->setContactBreakingThreshold(threshold);
  }
}

}  // namespace ggtwin::sim
