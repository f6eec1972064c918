// Cartesian velocity control of a RobotMultiBody's tool link: a 6-D twist of the tool
// (world frame) becomes joint velocities by damped least squares on the geometric
// Jacobian, scaled into the joint velocity limits, kept inside the position limits, and
// sent to the joint velocity motors on every physics step. Plus the IK that places the
// arm at a start pose.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "ggtwin/sim/robot_multibody.h"
#include "ggtwin/twist.h"

namespace ggtwin::sim {

struct ArmControlLimits {
  double max_linear_mps = 0.25;    // tool speed (paper's controller: <= 0.25 m/s)
  double max_angular_radps = 1.5;  // tool rotation rate
  double damping = 0.05;           // DLS damping lambda (m or rad)
  double joint_limit_margin_rad = 0.02;
  double effort_scale = 1.0;  // motor limit = URDF effort * scale
  // The controller integrates the commanded twist into a reference pose and adds
  // pose_gain * (reference - actual) so that gravity sag and solver drift do not
  // accumulate (1/s). 0 disables the correction.
  double pose_gain_per_s = 10.0;
};

// Joint velocities qd minimising |J qd - v|^2 + lambda^2 |qd|^2.
Eigen::VectorXd damped_least_squares(const Eigen::MatrixXd& J, const Eigen::VectorXd& v,
                                     double lambda);

// Joint positions putting `link` at T_root_target (root frame), starting from q_seed,
// moving only `dofs`; returns the best q found and sets *error_m (position error plus
// 0.1 m per rad of orientation error) when given. Limits are respected.
Eigen::VectorXd solve_ik(const RobotModel& model, int link, const Eigen::Isometry3d& T_root_target,
                         const Eigen::VectorXd& q_seed, const std::vector<int>& dofs,
                         int iterations = 300, double* error_m = nullptr);

class ArmVelocityController {
 public:
  ArmVelocityController(RobotMultiBody& robot, int tool_link, const ArmControlLimits& limits = {});
  // The twist of the tool frame's origin in the world frame; clipped to the limits.
  void command(const Twist& v_world_tool);
  // Zero twist; holds the pose reached now.
  void stop() {
    command(Twist::zero());
    have_reference_ = false;
  }
  [[nodiscard]] const Twist& commanded() const { return command_; }
  // Computes and applies the joint velocity targets for one physics step of dt_s.
  void step(double dt_s);
  // Forgets the reference pose (after the robot was teleported).
  void reset_reference() { have_reference_ = false; }
  [[nodiscard]] const std::vector<int>& arm_dofs() const { return dofs_; }
  [[nodiscard]] Eigen::Isometry3d T_world_tool() const { return robot_.T_world_link(tool_link_); }

 private:
  RobotMultiBody& robot_;
  int tool_link_;
  ArmControlLimits limits_;
  std::vector<int> dofs_;
  Twist command_;
  bool have_reference_ = false;
  Eigen::Isometry3d T_world_reference_ = Eigen::Isometry3d::Identity();
};

}  // namespace ggtwin::sim
