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
  // DLS damping lambda (m or rad), applied only near singularities: lambda^2 =
  // damping^2 (1 - (s/singular_threshold)^2) while the Jacobian's smallest singular
  // value s is below singular_threshold, else 0 (Nakamura-Maciejewski). A constant
  // lambda of 0.05 against the Mico's s of ~0.045 at ordinary poses (metres and
  // radians mixed) cut upward motion to ~70% and drifted it sideways.
  double damping = 0.05;
  double singular_threshold = 0.02;
  double joint_limit_margin_rad = 0.02;
  double effort_scale = 1.0;  // motor limit = URDF effort * scale
  // The controller integrates the commanded twist into a reference pose and adds
  // pose_gain * (reference - actual) so that gravity sag and solver drift do not
  // accumulate (1/s). 0 disables the correction.
  double pose_gain_per_s = 10.0;
  // How far the reference may run ahead of the tool (m, rad). A tool held back by
  // contact would otherwise let it run on, and a zero twist after the contact would
  // still drive the tool that far on: 20 mm into an object after a descent stopped on
  // it, the pads into the table after one that stopped 3 mm above its goal. A real
  // arm's Cartesian velocity mode stops where it is. 0 leaves the lead unbounded.
  double max_reference_lead_m = 0.001;
  double max_reference_lead_rad = 0.02;
  // Feed-forward gravity torques on every joint each step (RobotMultiBody::
  // compensate_gravity): without them the motors, solved iteratively, sag against
  // gravity and upward motion lags (28 of 50 mm in 1 s).
  bool gravity_compensation = true;
};

// solve_ik from a grid of seeds over the Mico's arm joints (plus q_hint first, when
// given, size dof()). Of the exact solutions (error < 1e-6) the best-conditioned one
// (largest smallest singular value of the Jacobian), else the lowest error; *error_m
// as in solve_ik. (The Mico's top-down reach is short: about 0.15-0.45 m from the base
// at table height, and the tool no higher than ~0.35 m.)
Eigen::VectorXd solve_ik_multistart(const RobotModel& model, int link,
                                    const Eigen::Isometry3d& T_root_target,
                                    double* error_m = nullptr,
                                    const Eigen::VectorXd* q_hint = nullptr);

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
  // Pulls the reference back to within the limits' lead of the tool.
  void bound_reference_lead(const Eigen::Isometry3d& T_world_tool);

  RobotMultiBody& robot_;
  int tool_link_;
  ArmControlLimits limits_;
  std::vector<int> dofs_;
  Twist command_;
  bool have_reference_ = false;
  Eigen::Isometry3d T_world_reference_ = Eigen::Isometry3d::Identity();
};

}  // namespace ggtwin::sim
