// Arm "kinematic_arm": an ideal Cartesian velocity-controlled end effector that
// integrates the commanded twist on every world step, with velocity limits, and
// carries a wrist camera. Stands in for a physical arm where dynamics do not matter.
#include <Eigen/Geometry>
#include <cmath>
#include <mutex>

#include "ggtwin/arm.h"
#include "ggtwin/error.h"
#include "ggtwin/transforms.h"
#include "ggtwin/world.h"
#include "ggtwin/wrist_camera_mount.h"

namespace {

using ggtwin::clip_norm;

class KinematicArm final : public ggtwin::Arm {
 public:
  void configure(const ggtwin::PluginContext& ctx) override {
    if (ctx.world == nullptr) {
      throw ggtwin::ConfigError(ctx.params.mark().str() +
                                ": kinematic_arm needs a world role to step it (at " + ctx.role +
                                ")");
    }
    const auto& p = ctx.params;
    // Tool frame: z points down along the approach, x is the closing direction.
    const Eigen::Vector3d start_xyz =
        p.get_vector("start_xyz_m", Eigen::Vector3d(0.0, 0.0, 0.4), "the tool's start position");
    const Eigen::Vector3d start_rpy =
        p.get_vector("start_rpy_rad", Eigen::Vector3d(M_PI, 0.0, 0.0),
                     "the tool's start orientation, roll-pitch-yaw (pi, 0, 0: pointing down)");
    T_base_tool_ = ggtwin::pose_from_xyz_rpy(start_xyz, start_rpy);
    T_tool_camera_ = ggtwin::read_T_tool_camera(p);
    max_linear_mps_ =
        p.get_double("max_linear_mps", 0.25, "the commanded tool speed is clipped to this");
    max_angular_radps_ = p.get_double("max_angular_radps", 1.5,
                                      "the commanded tool rotation rate is clipped to this");
    if (!(max_linear_mps_ > 0.0)) p.fail("max_linear_mps", "must be positive");
    if (!(max_angular_radps_ > 0.0)) p.fail("max_angular_radps", "must be positive");
    world_ = ctx.world;
    participant_ = world_->add_participant("kinematic_arm", [this](double dt) { integrate(dt); });
  }
  void cleanup() override {
    if (world_ != nullptr) world_->remove_participant(participant_);
    world_ = nullptr;
  }
  void deactivate() override { stop(); }

  [[nodiscard]] Eigen::Isometry3d T_base_tool() const override {
    std::lock_guard lock(mutex_);
    return T_base_tool_;
  }
  [[nodiscard]] Eigen::Isometry3d T_base_camera() const override {
    return T_base_tool() * T_tool_camera_;
  }
  void command_twist(const ggtwin::Twist& v) override {
    std::lock_guard lock(mutex_);
    command_.linear_mps = clip_norm(v.linear_mps, max_linear_mps_);
    command_.angular_radps = clip_norm(v.angular_radps, max_angular_radps_);
  }
  void stop() override {
    std::lock_guard lock(mutex_);
    command_ = ggtwin::Twist::zero();
  }

 private:
  void integrate(double dt_s) {
    std::lock_guard lock(mutex_);
    T_base_tool_.translation() += command_.linear_mps * dt_s;
    const double angle = command_.angular_radps.norm() * dt_s;
    if (angle > 0.0) {
      const Eigen::AngleAxisd step(angle, command_.angular_radps.normalized());
      T_base_tool_.linear() =
          (step * Eigen::Quaterniond(T_base_tool_.linear())).normalized().toRotationMatrix();
    }
  }

  mutable std::mutex mutex_;
  Eigen::Isometry3d T_base_tool_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_tool_camera_ = Eigen::Isometry3d::Identity();
  ggtwin::Twist command_;
  double max_linear_mps_ = 0.25;
  double max_angular_radps_ = 1.5;
  ggtwin::World* world_ = nullptr;
  int participant_ = 0;
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(
    KinematicArm, "kinematic_arm", "arm",
    "ideal Cartesian-velocity end effector with a wrist camera, stepped by the world")
