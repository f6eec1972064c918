// Arm "kinova_arm": a Kinova Mico in Cartesian velocity control over the Kinova USB API
// (loaded at run time). A 100 Hz thread keeps the arm's controller fed; the command
// goes stale (zero is sent) when the control loop stops commanding. Motion is refused
// until the scenario arms the plugin (`armed: true`): a deliberate step before a real
// arm moves.
#include <cmath>
#include <memory>
#include <stdexcept>

#include "ggtwin/arm.h"
#include "ggtwin/error.h"
#include "ggtwin/transforms.h"
#include "ggtwin/wrist_camera_mount.h"
#include "kinova_session.h"

namespace {

using ggtwin::clip_norm;

class KinovaArm final : public ggtwin::Arm {
 public:
  ~KinovaArm() override { session_.reset(); }

  void configure(const ggtwin::PluginContext& ctx) override {
    const auto& p = ctx.params;
    ggtwin::kinova::SessionOptions o;
    o.library =
        p.get_string("library", o.library, "the Kinova USB API library, loaded at run time");
    o.rate_hz = p.get_double("command_rate_hz", o.rate_hz, "commands sent to the arm per second");
    o.command_timeout_s = p.get_double("command_timeout_s", o.command_timeout_s,
                                       "a twist older than this is sent as zero");
    if (!(o.rate_hz > 0.0)) p.fail("command_rate_hz", "must be positive");
    if (!(o.command_timeout_s > 0.0)) p.fail("command_timeout_s", "must be positive");
    armed_ = p.get_bool("armed", false, "false: every command is sent as zero velocity");
    max_linear_mps_ =
        p.get_double("max_linear_mps", 0.2, "the commanded tool speed is clipped to this");
    max_angular_radps_ = p.get_double("max_angular_radps", 1.0,
                                      "the commanded tool rotation rate is clipped to this");
    if (!(max_linear_mps_ > 0.0)) p.fail("max_linear_mps", "must be positive");
    if (!(max_angular_radps_ > 0.0)) p.fail("max_angular_radps", "must be positive");
    // Tool frame (closed fingertips) in Kinova's end-effector frame, and the wrist
    // camera in the tool frame (defaults as robots/mico_kg2.urdf).
    // Read one by one: the order of function arguments is unspecified, the listing's is not.
    const Eigen::Vector3d tool_xyz =
        p.get_vector("tool_xyz_m", Eigen::Vector3d::Zero(),
                     "the tool frame's position in Kinova's end-effector frame");
    const Eigen::Vector3d tool_rpy =
        p.get_vector("tool_rpy_rad", Eigen::Vector3d::Zero(),
                     "the tool frame's orientation in Kinova's end-effector frame, roll-pitch-yaw");
    T_ee_tool_ = ggtwin::pose_from_xyz_rpy(tool_xyz, tool_rpy);
    T_tool_camera_ = ggtwin::read_T_tool_camera(p);
    logger_ = ctx.logger;
    if (p.describing()) return;  // describe mode: the arm is not opened
    session_ = ggtwin::kinova::Session::acquire(ctx.shared, o);
    if (!armed_ && logger_) {
      logger_->warn(
          "kinova_arm is not armed: every command is sent as zero velocity (set "
          "'armed: true' under arm: to allow motion)");
    }
  }
  void deactivate() override { stop(); }
  void cleanup() override {
    stop();
    session_.reset();
  }

  [[nodiscard]] Eigen::Isometry3d T_base_tool() const override {
    const auto& s = live();
    return ggtwin::kinova::pose_from_kinova(s.position().Coordinates) * T_ee_tool_;
  }
  [[nodiscard]] Eigen::Isometry3d T_base_camera() const override {
    return T_base_tool() * T_tool_camera_;
  }
  void command_twist(const ggtwin::Twist& v) override {
    auto& s = live();
    if (!armed_ || !v.linear_mps.allFinite() || !v.angular_radps.allFinite()) {
      s.stop_twist();
      return;
    }
    ggtwin::Twist out;
    out.linear_mps = clip_norm(v.linear_mps, max_linear_mps_);
    out.angular_radps = clip_norm(v.angular_radps, max_angular_radps_);
    s.command_twist(out);
  }
  void stop() override {
    if (session_) session_->stop_twist();
  }

 private:
  // The session, after checking the command thread saw no API failure; on one the arm
  // is stopped and the run ends with the reason.
  ggtwin::kinova::Session& live() const {
    if (!session_) throw std::runtime_error("kinova_arm: not configured");
    const std::string e = session_->error();
    if (!e.empty()) {
      session_->stop_twist();
      throw std::runtime_error("kinova_arm: " + e + "; arm stopped");
    }
    return *session_;
  }

  std::shared_ptr<ggtwin::kinova::Session> session_;
  bool armed_ = false;
  double max_linear_mps_ = 0.2;
  double max_angular_radps_ = 1.0;
  Eigen::Isometry3d T_ee_tool_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_tool_camera_ = Eigen::Isometry3d::Identity();
  std::shared_ptr<spdlog::logger> logger_;
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(KinovaArm, "kinova_arm", "arm",
                       "Kinova Mico Cartesian velocity over the Kinova USB API, 100 Hz watchdog")
