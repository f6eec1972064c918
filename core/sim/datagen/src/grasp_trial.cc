#include "ggtwin/sim/datagen/grasp_trial.h"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <functional>
#include <memory>

#include "ggtwin/sim/bullet_conversions.h"
#include "ggtwin/sim/object_shape.h"

namespace ggtwin::sim::datagen {
namespace {

btScalar s(double v) { return static_cast<btScalar>(v); }

// The gripper shape as Bullet's: a box, a cylinder along z, or a sphere.
std::unique_ptr<btConvexInternalShape> part_shape(const GripperBox& b) {
  const btVector3 half(s(0.5 * b.size_m.x()), s(0.5 * b.size_m.y()), s(0.5 * b.size_m.z()));
  std::unique_ptr<btConvexInternalShape> shape;
  switch (b.shape) {
    case GripperBox::Shape::box:
      shape = std::make_unique<btBoxShape>(half);
      break;
    case GripperBox::Shape::cylinder:
      shape = std::make_unique<btCylinderShapeZ>(half);
      break;
    case GripperBox::Shape::sphere:
      shape = std::make_unique<btSphereShape>(half.x());
      break;
  }
  shape->setMargin(s(kObjectMargin_m));
  return shape;
}

// The gripper's Bullet bodies, removed from the world on destruction (before the world).
class FloatingGripper {
 public:
  FloatingGripper(BulletWorld& world, const std::vector<GripperBox>& boxes,
                  const Eigen::Isometry3d& T_base_tool, double opening_m, const TrialOptions& o)
      : world_(world) {
    palm_shape_ = std::make_unique<btCompoundShape>();
    for (const GripperBox& b : boxes) {
      if (b.part == "finger_left" || b.part == "finger_right") continue;
      shapes_.push_back(part_shape(b));
      palm_shape_->addChildShape(to_bt(b.T_tool_box), shapes_.back().get());
    }
    palm_motion_ = std::make_unique<btDefaultMotionState>(to_bt(T_base_tool));
    btRigidBody::btRigidBodyConstructionInfo pci(0, palm_motion_.get(), palm_shape_.get());
    pci.m_friction = s(o.finger_friction);
    palm_ = std::make_unique<btRigidBody>(pci);
    palm_->setCollisionFlags(palm_->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    palm_->setActivationState(DISABLE_DEACTIVATION);
    world_.dynamics().addRigidBody(palm_.get());

    for (const GripperBox& b : boxes) {
      const int k = b.part == "finger_left" ? 0 : b.part == "finger_right" ? 1 : -1;
      if (k < 0) continue;
      shapes_.push_back(part_shape(b));
      btVector3 inertia(0, 0, 0);
      shapes_.back()->calculateLocalInertia(s(o.finger_mass_kg), inertia);
      finger_motion_[k] = std::make_unique<btDefaultMotionState>(to_bt(T_base_tool * b.T_tool_box));
      btRigidBody::btRigidBodyConstructionInfo ci(s(o.finger_mass_kg), finger_motion_[k].get(),
                                                  shapes_.back().get(), inertia);
      ci.m_friction = s(o.finger_friction);
      finger_[k] = std::make_unique<btRigidBody>(ci);
      finger_[k]->setSpinningFriction(s(o.finger_spinning_friction_m));
      finger_[k]->setActivationState(DISABLE_DEACTIVATION);
      world_.dynamics().addRigidBody(finger_[k].get());
      // Slider along the pad's own x axis, which points outwards (the URDF turns the
      // right finger's joint frame by pi about z): position 0 open, negative closing.
      const btTransform frame_palm = to_bt(b.T_tool_box);
      const btTransform frame_finger = btTransform::getIdentity();
      slider_[k] =
          std::make_unique<btSliderConstraint>(*palm_, *finger_[k], frame_palm, frame_finger, true);
      slider_[k]->setLowerLinLimit(s(-(0.5 * opening_m - 0.0005)));
      slider_[k]->setUpperLinLimit(0);
      slider_[k]->setLowerAngLimit(0);
      slider_[k]->setUpperAngLimit(0);
      world_.dynamics().addConstraint(slider_[k].get(), true);
    }
    force_n_ = o.force_limit_n;
  }
  ~FloatingGripper() {
    for (auto& c : slider_)
      if (c) world_.dynamics().removeConstraint(c.get());
    for (auto& f : finger_)
      if (f) world_.dynamics().removeRigidBody(f.get());
    world_.dynamics().removeRigidBody(palm_.get());
  }
  FloatingGripper(const FloatingGripper&) = delete;
  FloatingGripper& operator=(const FloatingGripper&) = delete;

  void move_to(const Eigen::Isometry3d& T_base_tool) {
    palm_motion_->setWorldTransform(to_bt(T_base_tool));
  }
  void close(double speed_mps) {
    for (auto& c : slider_) {
      c->setPoweredLinMotor(true);
      c->setTargetLinMotorVelocity(s(-speed_mps));
      c->setMaxLinMotorForce(s(force_n_));
    }
  }
  [[nodiscard]] FingerBodies fingers() const { return {{finger_[0].get()}, {finger_[1].get()}}; }

 private:
  BulletWorld& world_;
  std::vector<std::unique_ptr<btConvexInternalShape>> shapes_;
  std::unique_ptr<btCompoundShape> palm_shape_;
  std::unique_ptr<btDefaultMotionState> palm_motion_;
  std::unique_ptr<btRigidBody> palm_;
  std::unique_ptr<btDefaultMotionState> finger_motion_[2];
  std::unique_ptr<btRigidBody> finger_[2];
  std::unique_ptr<btSliderConstraint> slider_[2];
  double force_n_ = 20.0;
};

// Smooth 0 -> 1 over [0, 1] (zero velocity at both ends).
double ease(double x) { return 0.5 - 0.5 * std::cos(M_PI * std::clamp(x, 0.0, 1.0)); }

}  // namespace

TrialResult run_grasp_trial(BulletWorld& world, const std::vector<GripperBox>& boxes,
                            const Eigen::Isometry3d& T_base_tool, double opening_m,
                            const TrialOptions& o) {
  const double t0 = world.clock().now_s();
  const double dt = world.step_s();
  const Eigen::Vector3d up(0, 0, 1);
  auto at = [&](const Eigen::Vector3d& offset) {
    Eigen::Isometry3d T = T_base_tool;
    T.translation() += offset;
    return T;
  };
  FloatingGripper gripper(world, boxes, at(o.pregrasp_height_m * up), opening_m, o);
  // Runs `seconds` of simulated time with the tool at offset(phase in [0, 1]).
  auto run = [&](double seconds, const std::function<Eigen::Vector3d(double)>& offset) {
    const int n = std::max(1, static_cast<int>(std::lround(seconds / dt)));
    for (int i = 1; i <= n; ++i) {
      gripper.move_to(at(offset(static_cast<double>(i) / n)));
      world.step();
    }
  };
  TrialResult r;
  run(o.approach_s,
      [&](double x) -> Eigen::Vector3d { return (1.0 - ease(x)) * o.pregrasp_height_m * up; });
  gripper.close(o.finger_speed_mps);
  run(0.5 * opening_m / o.finger_speed_mps + o.close_extra_s,
      [](double) -> Eigen::Vector3d { return Eigen::Vector3d::Zero(); });

  // Who the closed fingers touch (before begin: no lift or slip).
  LiftTest lift_test;
  const LiftOutcome closed = lift_test.end(world, gripper.fingers(), o.lift_test);
  r.object_name = closed.object_name;
  if (closed.object_id < 0 || !(closed.touches_left || closed.touches_right)) {
    r.outcome = "no contact";
  } else if (!(closed.touches_left && closed.touches_right)) {
    r.outcome = "one finger";
  } else {
    lift_test.begin(world, gripper.fingers());
    const Eigen::Vector3d top = o.lift_m * up;
    run(o.lift_s, [&](double x) -> Eigen::Vector3d { return ease(x) * top; });
    const double w = 2.0 * M_PI;
    const double period_s = 1.0 / o.shake_hz;
    run(period_s, [&](double x) -> Eigen::Vector3d {
      return top + Eigen::Vector3d(o.shake_amplitude_m * std::sin(w * x), 0, 0);
    });
    run(period_s, [&](double x) -> Eigen::Vector3d {
      return top + Eigen::Vector3d(0, o.shake_amplitude_m * std::sin(w * x), 0);
    });
    run(o.hold_s, [&](double) -> Eigen::Vector3d { return top; });
    const LiftOutcome out = lift_test.end(world, gripper.fingers(), o.lift_test);
    r.object_name = out.object_name.empty() ? closed.object_name : out.object_name;
    r.success = out.success;
    if (out.success)
      r.outcome = "held";
    else if (out.object_id < 0 || !(out.touches_left && out.touches_right))
      r.outcome = "dropped";
    else if (out.slip_m > o.lift_test.max_slip_m)
      r.outcome = "slipped";
    else
      r.outcome = "not lifted";
  }
  r.sim_s = world.clock().now_s() - t0;
  return r;
}

}  // namespace ggtwin::sim::datagen
