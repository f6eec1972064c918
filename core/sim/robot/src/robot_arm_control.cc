#include "ggtwin/sim/robot_arm_control.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ggtwin::sim {
namespace {

Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Isometry3d& T,
                                       const Eigen::Isometry3d& target) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - T.translation();
  const Eigen::AngleAxisd aa(target.linear() * T.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

}  // namespace

Eigen::VectorXd damped_least_squares(const Eigen::MatrixXd& J, const Eigen::VectorXd& v,
                                     double lambda) {
  const Eigen::MatrixXd A =
      J * J.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(J.rows(), J.rows());
  return J.transpose() * A.ldlt().solve(v);
}

Eigen::VectorXd solve_ik(const RobotModel& model, int link, const Eigen::Isometry3d& T_root_target,
                         const Eigen::VectorXd& q_seed, const std::vector<int>& dofs,
                         int iterations, double* error_m) {
  const Eigen::VectorXd lo = model.lower_limits(), hi = model.upper_limits();
  Eigen::VectorXd q = q_seed;
  for (int d : dofs) q[d] = std::clamp(q[d], lo[d], hi[d]);
  auto err_of = [&](const Eigen::VectorXd& qq) {
    const auto e = pose_error(model.T_root_link(qq, link), T_root_target);
    return e.head<3>().norm() + 0.1 * e.tail<3>().norm();
  };
  double err = err_of(q);
  double lambda = 0.05;
  for (int it = 0; it < iterations && err > 1e-7; ++it) {
    const Eigen::MatrixXd Jfull = model.jacobian(q, link);
    Eigen::MatrixXd J(6, static_cast<int>(dofs.size()));
    for (std::size_t k = 0; k < dofs.size(); ++k) J.col(static_cast<int>(k)) = Jfull.col(dofs[k]);
    const auto e = pose_error(model.T_root_link(q, link), T_root_target);
    const Eigen::VectorXd dq = damped_least_squares(J, e, lambda);
    Eigen::VectorXd q_new = q;
    for (std::size_t k = 0; k < dofs.size(); ++k) {
      const int d = dofs[k];
      q_new[d] = std::clamp(q[d] + std::clamp(dq[static_cast<int>(k)], -0.3, 0.3), lo[d], hi[d]);
    }
    const double err_new = err_of(q_new);
    if (err_new < err) {
      q = q_new;
      err = err_new;
      lambda = std::max(1e-4, lambda * 0.5);
    } else {
      lambda *= 4.0;
      if (lambda > 10.0) break;
    }
  }
  if (error_m != nullptr) *error_m = err;
  return q;
}

Eigen::VectorXd solve_ik_multistart(const RobotModel& model, int link,
                                    const Eigen::Isometry3d& T_root_target, double* error_m,
                                    const Eigen::VectorXd* q_hint) {
  const std::vector<int> dofs = model.chain_dofs(link);
  Eigen::VectorXd best = Eigen::VectorXd::Zero(model.dof());
  double best_err = std::numeric_limits<double>::infinity();
  double best_smin = -1.0;
  constexpr double kSolved = 1e-6;
  // The smallest singular value of the chain's Jacobian: among exact solutions, the
  // best-conditioned one wins (room to move in every direction).
  auto smin_of = [&](const Eigen::VectorXd& q) {
    const Eigen::MatrixXd Jfull = model.jacobian(q, link);
    Eigen::MatrixXd J(6, static_cast<int>(dofs.size()));
    for (std::size_t k = 0; k < dofs.size(); ++k) J.col(static_cast<int>(k)) = Jfull.col(dofs[k]);
    return Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().minCoeff();
  };
  int solved = 0;
  auto attempt = [&](const Eigen::VectorXd& seed) {
    double e = 0;
    const Eigen::VectorXd q = solve_ik(model, link, T_root_target, seed, dofs, 300, &e);
    if (e < kSolved) {
      ++solved;
      const double sm = smin_of(q);
      if (best_err >= kSolved || sm > best_smin) {
        best_err = e;
        best_smin = sm;
        best = q;
      }
    } else if (e < best_err) {
      best_err = e;
      best = q;
    }
  };
  if (q_hint != nullptr && q_hint->size() == model.dof()) attempt(*q_hint);
  // Seeds over the shoulder, elbow and wrist configurations of a 6-dof arm (Mico
  // actuator angles); other arms' dofs beyond six stay at zero.
  for (double q2 : {2.6, 3.2, 3.8}) {
    for (double q3 : {1.0, 1.6, 4.7, 5.2}) {
      for (double q5 : {0.5, 3.14, 5.5}) {
        if (solved >= 8) break;
        Eigen::VectorXd seed = Eigen::VectorXd::Zero(model.dof());
        const double grid[6] = {0.0, q2, q3, 4.0, q5, 0.0};
        for (std::size_t k = 0; k < dofs.size() && k < 6; ++k) seed[dofs[k]] = grid[k];
        attempt(seed);
      }
    }
  }
  if (error_m != nullptr) *error_m = best_err;
  return best;
}

ArmVelocityController::ArmVelocityController(RobotMultiBody& robot, int tool_link,
                                             const ArmControlLimits& limits)
    : robot_(robot),
      tool_link_(tool_link),
      limits_(limits),
      dofs_(robot.model().chain_dofs(tool_link)) {}

void ArmVelocityController::command(const Twist& v) {
  command_.linear_mps = clip_norm(v.linear_mps, limits_.max_linear_mps);
  command_.angular_radps = clip_norm(v.angular_radps, limits_.max_angular_radps);
}

void ArmVelocityController::bound_reference_lead(const Eigen::Isometry3d& T_world_tool) {
  const Eigen::Vector3d lead = T_world_reference_.translation() - T_world_tool.translation();
  const double lead_m = lead.norm();
  if (limits_.max_reference_lead_m > 0.0 && lead_m > limits_.max_reference_lead_m) {
    T_world_reference_.translation() =
        T_world_tool.translation() + lead * (limits_.max_reference_lead_m / lead_m);
  }
  const Eigen::AngleAxisd turn(T_world_reference_.linear() * T_world_tool.linear().transpose());
  if (limits_.max_reference_lead_rad > 0.0 && turn.angle() > limits_.max_reference_lead_rad) {
    T_world_reference_.linear() =
        Eigen::AngleAxisd(limits_.max_reference_lead_rad, turn.axis()).toRotationMatrix() *
        T_world_tool.linear();
  }
}

void ArmVelocityController::step(double dt_s) {
  const RobotModel& model = robot_.model();
  const Eigen::VectorXd q = robot_.positions();
  const Eigen::Matrix3d R_base_world = robot_.T_world_base().linear().transpose();
  const Eigen::Isometry3d T_now = robot_.T_world_base() * model.T_root_link(q, tool_link_);
  if (!have_reference_) {
    T_world_reference_ = T_now;
    have_reference_ = true;
  }
  // Advance the reference by the commanded twist, then steer towards it.
  T_world_reference_.translation() += command_.linear_mps * dt_s;
  const double angle = command_.angular_radps.norm() * dt_s;
  if (angle > 0.0) {
    T_world_reference_.linear() = (Eigen::AngleAxisd(angle, command_.angular_radps.normalized()) *
                                   Eigen::Quaterniond(T_world_reference_.linear()))
                                      .normalized()
                                      .toRotationMatrix();
  }
  bound_reference_lead(T_now);
  const Eigen::Matrix<double, 6, 1> e = pose_error(T_now, T_world_reference_);
  Eigen::Matrix<double, 6, 1> v;
  v.head<3>() =
      R_base_world * clip_norm(command_.linear_mps + limits_.pose_gain_per_s * e.head<3>(),
                               limits_.max_linear_mps);
  v.tail<3>() =
      R_base_world * clip_norm(command_.angular_radps + limits_.pose_gain_per_s * e.tail<3>(),
                               limits_.max_angular_radps);
  const Eigen::MatrixXd Jfull = model.jacobian(q, tool_link_);
  const int n = static_cast<int>(dofs_.size());
  Eigen::MatrixXd J(6, n);
  for (int k = 0; k < n; ++k) J.col(k) = Jfull.col(dofs_[k]);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const double s_min = svd.singularValues().minCoeff();
  double lambda = 0.0;
  if (s_min < limits_.singular_threshold) {
    const double r = s_min / limits_.singular_threshold;
    lambda = limits_.damping * std::sqrt(1.0 - r * r);
  }
  Eigen::VectorXd qd = damped_least_squares(J, v, std::max(lambda, 1e-6));
  // Keep the direction: scale all joints down together into their velocity limits.
  double scale = 1.0;
  for (int k = 0; k < n; ++k) {
    const double vmax = model.dof_joint(dofs_[k]).velocity_limit;
    if (vmax > 0.0 && std::abs(qd[k]) > vmax) scale = std::min(scale, vmax / std::abs(qd[k]));
  }
  qd *= scale;
  // Position limits: never step past lower/upper (minus a margin).
  for (int k = 0; k < n; ++k) {
    const RobotJoint& j = model.dof_joint(dofs_[k]);
    if (!std::isfinite(j.lower)) continue;
    const double lo = j.lower + limits_.joint_limit_margin_rad;
    const double hi = j.upper - limits_.joint_limit_margin_rad;
    const double qk = q[dofs_[k]];
    qd[k] = std::clamp(qd[k], std::min(0.0, (lo - qk) / dt_s), std::max(0.0, (hi - qk) / dt_s));
  }
  if (limits_.gravity_compensation) robot_.compensate_gravity();
  for (int k = 0; k < n; ++k) {
    const RobotJoint& j = model.dof_joint(dofs_[k]);
    robot_.set_motor(dofs_[k], qd[k], j.effort_limit * limits_.effort_scale, dt_s);
  }
}

}  // namespace ggtwin::sim
