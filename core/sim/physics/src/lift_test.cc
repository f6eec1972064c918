#include "ggtwin/sim/lift_test.h"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <vector>

#include "ggtwin/error.h"
#include "ggtwin/sim/contact_scan.h"

namespace ggtwin::sim {

void LiftTest::begin(const PhysicsWorld& world, const FingerBodies& fingers) {
  start_.clear();
  start_z_.clear();
  if (fingers.left.empty()) throw InputError("lift test: no left finger bodies");
  const btTransform T_finger = fingers.left.front()->getWorldTransform();
  for (const SimObject& o : world.objects()) {
    start_[o.id] = T_finger.inverse() * o.body->getWorldTransform();
    start_z_[o.id] = static_cast<double>(o.body->getWorldTransform().getOrigin().z());
  }
}

LiftOutcome LiftTest::end(PhysicsWorld& world, const FingerBodies& fingers,
                          const LiftTestOptions& options) const {
  if (fingers.left.empty() || fingers.right.empty())
    throw InputError("lift test: both fingers need at least one body");
  struct Touch {
    bool left = false, right = false, table = false;
    double force_left = 0, force_right = 0;
  };
  std::map<int, Touch> touch;
  const auto thresh = static_cast<btScalar>(options.contact_distance_m);
  btDispatcher& d = *world.dynamics().getDispatcher();
  std::vector<const btCollisionObject*> both = fingers.left;
  both.insert(both.end(), fingers.right.begin(), fingers.right.end());
  auto left = [&fingers](const btCollisionObject* o) {
    return std::find(fingers.left.begin(), fingers.left.end(), o) != fingers.left.end();
  };
  for_each_outside_contact(d, both, nullptr, [&](const OutsideContact& c) {
    const int id = world.object_id_of(c.other);
    if (id < 0 || c.point->getDistance() > thresh) return;
    Touch& t = touch[id];
    const double force_n = static_cast<double>(c.point->getAppliedImpulse()) / world.step_s();
    if (left(c.ours)) {
      t.left = true;
      t.force_left += force_n;
    } else {
      t.right = true;
      t.force_right += force_n;
    }
  });
  for_each_outside_contact(d, {world.table_body()}, nullptr, [&](const OutsideContact& c) {
    const int id = world.object_id_of(c.other);
    if (id >= 0 && c.point->getDistance() <= thresh) touch[id].table = true;
  });
  // Judge the object held by both fingers (largest grip), else one touching a finger.
  int chosen = -1;
  double best = -1;
  for (const auto& [id, t] : touch) {
    const double score = (t.left && t.right ? 1e9 : 0.0) + ((t.left || t.right) ? 1e6 : -1e12) +
                         t.force_left + t.force_right;
    if ((t.left || t.right) && score > best) {
      best = score;
      chosen = id;
    }
  }
  LiftOutcome out;
  if (chosen < 0) {
    out.reason = "no object touches the fingers";
    return out;
  }
  SimObject b;
  for (SimObject& o : world.objects())
    if (o.id == chosen) b = std::move(o);
  const Touch& t = touch.at(chosen);
  out.object_id = chosen;
  out.object_name = b.name;
  out.touches_left = t.left;
  out.touches_right = t.right;
  out.touches_table = t.table;
  out.force_left_n = t.force_left;
  out.force_right_n = t.force_right;
  out.height_m = world.object_z_range_m(chosen).x() - world.table_top_z_m();
  const btTransform& T_now = b.body->getWorldTransform();
  if (const auto it = start_.find(chosen); it != start_.end()) {
    const btTransform T_fo = fingers.left.front()->getWorldTransform().inverse() * T_now;
    out.slip_m = static_cast<double>((T_fo.getOrigin() - it->second.getOrigin()).length());
    out.lift_m = static_cast<double>(T_now.getOrigin().z()) - start_z_.at(chosen);
  }
  if (!(t.left && t.right)) {
    out.reason = "object not held between both fingers";
  } else if (t.table) {
    out.reason = "object touches the table";
  } else if (out.height_m < options.min_height_m) {
    out.reason = "object not lifted off the table";
  } else if (out.slip_m > options.max_slip_m) {
    out.reason = "object slipped in the fingers";
  } else {
    out.success = true;
    out.reason = "held";
  }
  return out;
}

}  // namespace ggtwin::sim
