// The contact scan shared by the gripper's touch, the arm's tool force and the lift
// test: on a stack (ground, box A, box B on A) it reports A's contacts with the ground
// and with B, never a contact inside the group, and always names the group's member.
#include "ggtwin/sim/contact_scan.h"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <vector>

#include "bare_bullet_world.h"

namespace {

struct Stack {
  ggtwin::test::BareBulletWorld w;
  btBoxShape ground_shape{btVector3(0.5, 0.5, 0.05)};
  btBoxShape box_shape{btVector3(0.02, 0.02, 0.02)};
  std::vector<std::unique_ptr<btDefaultMotionState>> motion;
  std::vector<std::unique_ptr<btRigidBody>> bodies;

  btRigidBody* add(btCollisionShape* shape, double mass, double z) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(static_cast<btScalar>(mass), inertia);
    motion.push_back(std::make_unique<btDefaultMotionState>(
        btTransform(btQuaternion::getIdentity(), btVector3(0, 0, static_cast<btScalar>(z)))));
    bodies.push_back(std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(
        static_cast<btScalar>(mass), motion.back().get(), shape, inertia)));
    w.world.addRigidBody(bodies.back().get());
    return bodies.back().get();
  }
  ~Stack() {
    for (auto& b : bodies) w.world.removeRigidBody(b.get());
  }
};

TEST(ContactScan, ReportsContactsWithTheOutsideOnlyNamingTheGroupsMember) {
  Stack s;
  const btRigidBody* ground = s.add(&s.ground_shape, 0.0, -0.05);
  const btRigidBody* a = s.add(&s.box_shape, 0.1, 0.02);
  const btRigidBody* b = s.add(&s.box_shape, 0.1, 0.06);
  for (int i = 0; i < 120; ++i) s.w.step();

  std::set<const btCollisionObject*> others;
  int points = 0;
  ggtwin::sim::for_each_outside_contact(s.w.dispatcher, {a}, nullptr,
                                        [&](const ggtwin::sim::OutsideContact& c) {
                                          EXPECT_EQ(c.ours, a);
                                          EXPECT_NE(c.other, a);
                                          others.insert(c.other);
                                          ++points;
                                        });
  EXPECT_EQ(others, (std::set<const btCollisionObject*>{ground, b}));
  EXPECT_GE(points, 8);  // a face on the ground and a face under B: four corners each

  // With B in the group, A-B is inside it: only the ground remains, touched by A.
  others.clear();
  ggtwin::sim::for_each_outside_contact(s.w.dispatcher, {a, b}, nullptr,
                                        [&](const ggtwin::sim::OutsideContact& c) {
                                          EXPECT_EQ(c.ours, a);
                                          others.insert(c.other);
                                          // Bullet's normal points from body 1 to body 0; A sits on
                                          // the ground, so from the ground up into A exactly when A
                                          // is body 0 (the sign sim_arm's tool force uses).
                                          const double up = c.point->m_normalWorldOnB.z();
                                          EXPECT_GT(c.ours_is_body0 ? up : -up, 0.9);
                                        });
  EXPECT_EQ(others, (std::set<const btCollisionObject*>{ground}));
}

}  // namespace
