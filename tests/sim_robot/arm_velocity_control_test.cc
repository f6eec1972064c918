// Cartesian velocity control of the simulated Mico: a commanded tool twist held for 1 s
// in a Bullet world moves the tool about as commanded, within the velocity limits, and a
// zero twist stops the tool where it is, even after something held it back.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "bare_bullet_world.h"
#include "ggtwin/sim/robot_arm_control.h"

namespace {

using ggtwin::sim::RobotModel;

Eigen::Isometry3d top_down(const Eigen::Vector3d& xyz) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = xyz;
  return T;
}

class ArmVelocityControl : public ::testing::Test {
 protected:
  void SetUp() override {
    double err = 1;
    const Eigen::VectorXd q = ggtwin::sim::solve_ik_multistart(
        model, tool, top_down(Eigen::Vector3d(0.40, 0.0, 0.30)), &err);
    ASSERT_LT(err, 1e-5);
    robot.set_positions(q);
  }
  // Runs the controller for `seconds`; returns the largest |joint velocity| / its limit.
  double run(ggtwin::sim::ArmVelocityController& arm, double seconds) {
    double worst = 0;
    const int steps = static_cast<int>(std::lround(seconds / w.step_s));
    for (int i = 0; i < steps; ++i) {
      arm.step(w.step_s);
      w.step();
      const Eigen::VectorXd qd = robot.velocities();
      for (int d : arm.arm_dofs())
        worst = std::max(worst, std::abs(qd[d]) / model.dof_joint(d).velocity_limit);
    }
    return worst;
  }
  RobotModel model = RobotModel::from_urdf_file(ggtwin::test::robot_urdf());
  ggtwin::test::BareBulletWorld w;
  ggtwin::sim::RobotMultiBody robot{model, w.world};
  int tool = model.link_index("tool_frame");
};

TEST_F(ArmVelocityControl, IkPlacesTheToolTopDown) {
  const Eigen::Isometry3d T = robot.T_world_link(tool);
  EXPECT_LT((T.translation() - Eigen::Vector3d(0.40, 0.0, 0.30)).norm(), 1e-4);
  EXPECT_LT((T.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-4);
}

TEST_F(ArmVelocityControl, ZeroTwistHoldsThePoseAgainstGravity) {
  ggtwin::sim::ArmVelocityController arm(robot, tool);
  const Eigen::Isometry3d T0 = robot.T_world_link(tool);
  run(arm, 1.0);
  EXPECT_LT((robot.T_world_link(tool).translation() - T0.translation()).norm(), 0.003);
}

TEST_F(ArmVelocityControl, CommandedTwistMovesTheToolAsCommandedForOneSecond) {
  ggtwin::sim::ArmVelocityController arm(robot, tool);
  const Eigen::Isometry3d T0 = robot.T_world_link(tool);
  ggtwin::Twist v;
  v.linear_mps = Eigen::Vector3d(0.03, -0.04, -0.05);
  v.angular_radps = Eigen::Vector3d(0, 0, 0.3);
  arm.command(v);
  const double worst = run(arm, 1.0);
  const Eigen::Isometry3d T1 = robot.T_world_link(tool);
  const Eigen::Vector3d moved = T1.translation() - T0.translation();
  EXPECT_LT((moved - v.linear_mps).norm(), 0.1 * v.linear_mps.norm()) << moved.transpose();
  const Eigen::AngleAxisd turn(T1.linear() * T0.linear().transpose());
  EXPECT_NEAR((turn.angle() * turn.axis()).z(), 0.3, 0.03);
  EXPECT_LE(worst, 1.05);  // joint velocity limits (5% for the solver's overshoot)
}

// Upward motion at the Cartesian limit once lagged (28 of 50 mm in 1 s). Causes: a
// constant DLS damping (0.05) as large as the Jacobian's smallest singular value at
// ordinary poses (now damping only near singularities), the pose correction clipped
// away at the limit, the motors sagging against gravity in 50 Gauss-Seidel
// iterations (now gravity feed-forward), and the fixture's pose (0.40, 0, 0.30) lying
// at the edge of the Mico's top-down reach (5 cm higher is out of reach). So this
// test starts from a well-conditioned pose.
TEST_F(ArmVelocityControl, TwistBeyondTheCartesianLimitIsClipped) {
  double err = 1;
  robot.set_positions(ggtwin::sim::solve_ik_multistart(
      model, tool, top_down(Eigen::Vector3d(0.30, 0.0, 0.20)), &err));
  ASSERT_LT(err, 1e-5);
  ggtwin::sim::ArmControlLimits limits;
  limits.max_linear_mps = 0.05;
  ggtwin::sim::ArmVelocityController arm(robot, tool, limits);
  const Eigen::Vector3d p0 = robot.T_world_link(tool).translation();
  ggtwin::Twist v;
  v.linear_mps = Eigen::Vector3d(0, 0, 1.0);  // 1 m/s up: far above the limit
  arm.command(v);
  EXPECT_NEAR(arm.commanded().linear_mps.norm(), 0.05, 1e-12);
  run(arm, 1.0);
  const Eigen::Vector3d moved = robot.T_world_link(tool).translation() - p0;
  EXPECT_NEAR(moved.z(), 0.05, 0.006)
      << robot.positions().transpose() << " lo " << model.lower_limits().transpose() << " hi "
      << model.upper_limits().transpose();
  EXPECT_LT(moved.head<2>().norm(), 0.005);
}

// A descent blocked by a plate for 1 s, then the plate gone (an object that gave way, a
// finger that slid off it) and a zero twist: the tool stays within the reference's lead
// of where it was stopped. An unbounded reference ran 50 mm ahead and took the tool
// after it: the twin's fingers went 20 mm into objects after a descent stopped on them.
TEST_F(ArmVelocityControl, ZeroTwistAfterABlockedDescentStopsTheTool) {
  auto run_blocked_descent = [this](double max_lead_m) {
    SetUp();
    btBoxShape plate_shape(btVector3(0.05f, 0.05f, 0.01f));
    btRigidBody plate(0.0f, nullptr, &plate_shape);
    const Eigen::Vector3d p0 = robot.T_world_link(tool).translation();
    plate.setWorldTransform(
        btTransform(btQuaternion::getIdentity(),
                    btVector3(static_cast<btScalar>(p0.x()), static_cast<btScalar>(p0.y()),
                              static_cast<btScalar>(p0.z() - 0.05))));
    w.world.addRigidBody(&plate);
    ggtwin::sim::ArmControlLimits limits;
    limits.max_reference_lead_m = max_lead_m;
    ggtwin::sim::ArmVelocityController arm(robot, tool, limits);
    ggtwin::Twist down;
    down.linear_mps = Eigen::Vector3d(0, 0, -0.05);
    arm.command(down);
    run(arm, 2.0);  // contact after about 0.7 s
    const double stopped_z = robot.T_world_link(tool).translation().z();
    w.world.removeRigidBody(&plate);
    arm.command(ggtwin::Twist::zero());
    run(arm, 1.0);
    return std::pair{p0.z() - stopped_z, stopped_z - robot.T_world_link(tool).translation().z()};
  };
  const auto [descended_m, sank_m] = run_blocked_descent(0.001);
  EXPECT_LT(descended_m, 0.05);  // the plate held the tool back
  EXPECT_LT(std::abs(sank_m), 0.002) << "descended " << descended_m;
  const auto [unbounded_descended_m, unbounded_sank_m] = run_blocked_descent(0.0);
  EXPECT_LT(unbounded_descended_m, 0.05);
  EXPECT_GT(unbounded_sank_m, 0.02) << "the unbounded reference no longer runs ahead";
}

}  // namespace
