// Controller "open_loop" (paper Sec. V-E1): take the best grasp of the first frame,
// move to a pre-grasp pose `pregrasp_height_m` above it with the gripper aligned,
// descend until the grasp pose is reached or contact is felt, close, lift back to the
// start height. Velocities are proportional to the pose error and clipped.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "ggtwin/controller.h"
#include "ggtwin/error.h"
#include "ggtwin/grasp.h"

namespace {

enum class Phase { wait_for_grasp, pregrasp, descend, close, lift, done };

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::wait_for_grasp:
      return "wait_for_grasp";
    case Phase::pregrasp:
      return "pregrasp";
    case Phase::descend:
      return "descend";
    case Phase::close:
      return "close";
    case Phase::lift:
      return "lift";
    case Phase::done:
      return "done";
  }
  return "?";
}

class OpenLoopController final : public ggtwin::Controller {
 public:
  void configure(const ggtwin::PluginContext& ctx) override {
    const auto& p = ctx.params;
    pregrasp_height_m_ = p.get_double("pregrasp_height_m", 0.17);
    gain_ = p.get_double("gain", 2.5);
    max_linear_mps_ = p.get_double("max_linear_mps", 0.15);
    max_yaw_radps_ = p.get_double("max_yaw_radps", 1.5);
    tolerance_m_ = p.get_double("tolerance_m", 0.003);
    close_force_n_ = p.get_double("close_force_n", 20.0);
    close_time_s_ = p.get_double("close_time_s", 1.0);
    if (!(gain_ > 0.0)) p.fail("gain", "must be positive");
    if (!(tolerance_m_ > 0.0)) p.fail("tolerance_m", "must be positive");
  }

  void begin_attempt(std::uint64_t /*seed*/) override {
    phase_ = Phase::wait_for_grasp;
    have_start_ = false;
  }

  ggtwin::ControlCommand update(const ggtwin::Observation& obs) override {
    if (!have_start_) {
      start_height_m_ = obs.T_base_tool.translation().z();
      have_start_ = true;
    }
    ggtwin::ControlCommand cmd;
    const Eigen::Vector3d p = obs.T_base_tool.translation();
    switch (phase_) {
      case Phase::wait_for_grasp:
        if (obs.detection != nullptr && !obs.detection->world_grasps.empty()) {
          target_ = obs.detection->world_grasps.front();
          phase_ = Phase::pregrasp;
        }
        break;
      case Phase::pregrasp: {
        const Eigen::Vector3d goal = target_.position_m + Eigen::Vector3d(0, 0, pregrasp_height_m_);
        cmd = servo(obs, goal);
        cmd.gripper = ggtwin::GripperCommandKind::width;
        cmd.gripper_value = std::clamp(target_.width_m, 0.0, obs.gripper.max_width_m);
        if ((goal - p).norm() < tolerance_m_ && std::abs(yaw_error(obs)) < 0.02)
          phase_ = Phase::descend;
        break;
      }
      case Phase::descend:
        cmd = servo(obs, target_.position_m);
        if ((target_.position_m - p).norm() < tolerance_m_ || obs.gripper.in_contact) {
          phase_ = Phase::close;
          close_started_s_ = obs.time_s;
        }
        break;
      case Phase::close:
        cmd.gripper = ggtwin::GripperCommandKind::width;
        cmd.gripper_value = 0.0;
        cmd.gripper_force_limit_n = close_force_n_;
        if (obs.time_s - close_started_s_ >= close_time_s_) phase_ = Phase::lift;
        break;
      case Phase::lift: {
        const Eigen::Vector3d goal(p.x(), p.y(), start_height_m_);
        cmd = servo(obs, goal);
        if (std::abs(start_height_m_ - p.z()) < tolerance_m_) phase_ = Phase::done;
        break;
      }
      case Phase::done:
        cmd.finished = true;
        break;
    }
    cmd.phase = phase_name(phase_);
    return cmd;
  }

 private:
  // Yaw of the tool's closing axis (x) relative to the grasp axis, wrapped by pi.
  [[nodiscard]] double yaw_error(const ggtwin::Observation& obs) const {
    const Eigen::Vector3d x = obs.T_base_tool.linear().col(0);
    return ggtwin::wrap_grasp_angle(target_.angle_rad - std::atan2(x.y(), x.x()));
  }

  ggtwin::ControlCommand servo(const ggtwin::Observation& obs, const Eigen::Vector3d& goal) const {
    ggtwin::ControlCommand cmd;
    Eigen::Vector3d v = gain_ * (goal - obs.T_base_tool.translation());
    const double n = v.norm();
    if (n > max_linear_mps_) v *= max_linear_mps_ / n;
    cmd.v_base_tool.linear_mps = v;
    cmd.v_base_tool.angular_radps.z() =
        std::clamp(gain_ * yaw_error(obs), -max_yaw_radps_, max_yaw_radps_);
    return cmd;
  }

  double pregrasp_height_m_ = 0.17, gain_ = 2.5, max_linear_mps_ = 0.15, max_yaw_radps_ = 1.5;
  double tolerance_m_ = 0.003, close_force_n_ = 20.0, close_time_s_ = 1.0;
  Phase phase_ = Phase::wait_for_grasp;
  ggtwin::WorldGrasp target_;
  bool have_start_ = false;
  double start_height_m_ = 0.0, close_started_s_ = 0.0;
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(OpenLoopController, "open_loop", "controller",
                       "paper Sec. V-E1: one frame, pre-grasp, descend, close, lift")
