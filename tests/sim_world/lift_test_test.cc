// The lift test with two kinematic box "fingers" made here: a box squeezed between
// them and lifted is held; fingers that close beside a thin object lift nothing.
#include "ggtwin/sim/lift_test.h"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <memory>

#include "ggtwin/sim/bullet_world.h"

namespace ggtwin::sim {
namespace {

// Two kinematic boxes closing along x about `center`, then lifting along z.
class KinematicFingers {
 public:
  KinematicFingers(BulletWorld& world, const Eigen::Vector3d& center, double open_gap_m)
      : world_(world), shape_(btVector3(0.005f, 0.015f, 0.02f)), center_(center), gap_(open_gap_m) {
    shape_.setMargin(0.001f);
    for (int i = 0; i < 2; ++i) {
      motion_[i] = std::make_unique<btDefaultMotionState>(pose(i));
      btRigidBody::btRigidBodyConstructionInfo ci(0, motion_[i].get(), &shape_);
      ci.m_friction = 1.0f;
      body_[i] = std::make_unique<btRigidBody>(ci);
      body_[i]->setCollisionFlags(body_[i]->getCollisionFlags() |
                                  btCollisionObject::CF_KINEMATIC_OBJECT);
      body_[i]->setActivationState(DISABLE_DEACTIVATION);
      world_.dynamics().addRigidBody(body_[i].get());
    }
    participant_ = world_.add_participant("fingers", [this](double dt) { move(dt); });
  }
  ~KinematicFingers() {
    world_.remove_participant(participant_);
    for (auto& b : body_) world_.dynamics().removeRigidBody(b.get());
  }
  FingerBodies bodies() const { return {{body_[0].get()}, {body_[1].get()}}; }
  void close_to(double gap_m, double speed_mps) { target_gap_ = gap_m, close_speed_ = speed_mps; }
  void lift(double speed_mps) { lift_speed_ = speed_mps; }
  void run(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds / world_.step_s()); ++i) world_.step();
  }

 private:
  btTransform pose(int i) const {
    const double x = center_.x() + (i == 0 ? -1 : 1) * (0.5 * gap_ + 0.005);
    return btTransform(btQuaternion::getIdentity(),
                       btVector3(static_cast<btScalar>(x), static_cast<btScalar>(center_.y()),
                                 static_cast<btScalar>(center_.z())));
  }
  void move(double dt) {
    if (gap_ > target_gap_) gap_ = std::max(target_gap_, gap_ - close_speed_ * dt);
    center_.z() += lift_speed_ * dt;
    for (int i = 0; i < 2; ++i) motion_[i]->setWorldTransform(pose(i));
  }
  BulletWorld& world_;
  btBoxShape shape_;
  std::unique_ptr<btDefaultMotionState> motion_[2];
  std::unique_ptr<btRigidBody> body_[2];
  Eigen::Vector3d center_;
  double gap_, target_gap_ = 1.0, close_speed_ = 0.0, lift_speed_ = 0.0;
  int participant_ = 0;
};

ObjectSpec box(double size_m, double mass_kg) {
  ObjectSpec o;
  o.name = "test_box";
  o.mass_kg = mass_kg;
  o.friction = 1.0;
  ShapePart p;
  p.kind = ShapePart::Kind::box;
  p.size_m = Eigen::Vector3d::Constant(size_m);
  o.parts.push_back(p);
  return o;
}

LiftOutcome grasp_and_lift(BulletWorld& world, double finger_offset_x_m, double object_size_m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, 0.5 * object_size_m);
  world.add_object(box(object_size_m, 0.1), T);
  world.settle(0.5);
  KinematicFingers fingers(world, Eigen::Vector3d(0.45 + finger_offset_x_m, 0.0, 0.022), 0.07);
  fingers.close_to(object_size_m - 0.003, 0.05);  // 1.5 mm squeeze on each side
  fingers.run(1.0);
  LiftTest lift;
  lift.begin(world, fingers.bodies());
  fingers.lift(0.1);
  fingers.run(2.0);  // 0.2 m up
  fingers.lift(0.0);
  fingers.run(1.0);  // hold
  return lift.end(world, fingers.bodies());
}

TEST(LiftTest, BoxSqueezedBetweenTwoFingersAndLiftedIsHeld) {
  BulletWorld world;
  const LiftOutcome out = grasp_and_lift(world, 0.0, 0.04);
  EXPECT_TRUE(out.success) << out.reason;
  EXPECT_EQ(out.object_name, "test_box");
  EXPECT_TRUE(out.touches_left && out.touches_right);
  EXPECT_FALSE(out.touches_table);
  EXPECT_GT(out.height_m, 0.15);
  EXPECT_GT(out.lift_m, 0.15);
  EXPECT_LT(out.slip_m, 0.02);
  // Friction must carry the weight (0.98 N): both normal forces are well above zero.
  EXPECT_GT(out.force_left_n, 0.3);
  EXPECT_GT(out.force_right_n, 0.3);
}

TEST(LiftTest, FingersThatMissTheObjectFail) {
  BulletWorld world;
  // Closing 60 mm beside a 20 mm box: the fingers meet on empty table.
  const LiftOutcome out = grasp_and_lift(world, 0.06, 0.02);
  EXPECT_FALSE(out.success);
  EXPECT_EQ(out.object_id, -1) << out.reason;
  EXPECT_EQ(world.objects().front().T_base_object.translation().z() < 0.02, true);
}

}  // namespace
}  // namespace ggtwin::sim
