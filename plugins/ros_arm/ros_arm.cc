// Arm "ros_arm": a Kinova arm through the kinova-ros driver. Publishes
// kinova_msgs/PoseVelocity on /<robot>_driver/in/cartesian_velocity at 100 Hz from its
// own thread (the latest command while fresh, zero after: a watchdog) and reads
// geometry_msgs/PoseStamped from /<robot>_driver/out/tool_pose. A driver that stops
// publishing is detected on the next cycle, and so is a master that stops answering:
// zero is sent and the run ends with the reason. Motion is refused until the scenario arms the
// plugin (`armed: true`). tool_force_n comes from geometry_msgs/WrenchStamped on out/tool_wrench
// (the driver's Cartesian force estimate, base frame). A driver that never publishes it (no force
// estimation) leaves it nullopt, and the controllers fall back to finger contact.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/WrenchStamped.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "ggtwin/arm.h"
#include "ggtwin/error.h"
#include "ggtwin/hw/frozen_reading.h"
#include "ggtwin/hw/periodic_thread.h"
#include "ggtwin/transforms.h"
#include "ggtwin/wrist_camera_mount.h"
#include "kinova_msgs.h"
#include "ros_node.h"

namespace {

using ggtwin::ros_bridge::PluginNode;
using Clock = std::chrono::steady_clock;

using ggtwin::clip_norm;

class RosArm final : public ggtwin::Arm {
 public:
  void configure(const ggtwin::PluginContext& ctx) override {
    const auto& p = ctx.params;
    const std::string robot = p.get_string(
        "robot", "m1n6s200", "the kinova-ros robot type, which names the driver's topics");
    velocity_topic_ = p.get_string(
        "velocity_topic", ggtwin::ros_bridge::driver_topic(robot, "in/cartesian_velocity"),
        {"kinova_msgs/PoseVelocity commands go here", "/<robot>_driver/in/cartesian_velocity"});
    pose_topic_ = p.get_string(
        "pose_topic", ggtwin::ros_bridge::driver_topic(robot, "out/tool_pose"),
        {"geometry_msgs/PoseStamped of the tool comes from here", "/<robot>_driver/out/tool_pose"});
    wrench_topic_ =
        p.get_string("wrench_topic", ggtwin::ros_bridge::driver_topic(robot, "out/tool_wrench"),
                     {"geometry_msgs/WrenchStamped of the tool force comes from here",
                      "/<robot>_driver/out/tool_wrench"});
    rate_hz_ = p.get_double("command_rate_hz", 100.0, "commands published per second");
    const double command_timeout_s =
        p.get_double("command_timeout_s", 0.05, "a twist older than this is sent as zero");
    pose_timeout_s_ = p.get_double("pose_timeout_s", 0.5,
                                   "a tool pose older than this stops the arm and the run");
    const double startup_timeout_s = p.get_double(
        "startup_timeout_s", 10.0, "configure fails without a first tool pose by then");
    armed_ = p.get_bool("armed", false, "false: every command is sent as zero velocity");
    max_linear_mps_ =
        p.get_double("max_linear_mps", 0.2, "the commanded tool speed is clipped to this");
    max_angular_radps_ = p.get_double("max_angular_radps", 1.0,
                                      "the commanded tool rotation rate is clipped to this");
    for (const char* k : {"command_rate_hz", "command_timeout_s", "pose_timeout_s",
                          "startup_timeout_s", "max_linear_mps", "max_angular_radps"}) {
      if (!(p.get_double(k, 1.0) > 0.0)) p.fail(k, "must be positive");
    }
    twist_.set_timeout(command_timeout_s);
    frozen_ = ggtwin::hw::FrozenReadingWatch(pose_timeout_s_, 0.005);
    // Read one by one: the order of function arguments is unspecified, the listing's is not.
    const Eigen::Vector3d tool_xyz =
        p.get_vector("tool_xyz_m", Eigen::Vector3d::Zero(),
                     "the tool frame's position in the driver's tool pose frame");
    const Eigen::Vector3d tool_rpy = p.get_vector(
        "tool_rpy_rad", Eigen::Vector3d::Zero(),
        "the tool frame's orientation in the driver's tool pose frame, roll-pitch-yaw");
    T_ee_tool_ = ggtwin::pose_from_xyz_rpy(tool_xyz, tool_rpy);
    T_tool_camera_ = ggtwin::read_T_tool_camera(p);
    if (p.describing()) return;  // describe mode: no ROS node
    if (!armed_ && ctx.logger) {
      ctx.logger->warn(
          "ros_arm is not armed: every command is sent as zero velocity (set "
          "'armed: true' under arm: to allow motion)");
    }
    node_ = std::make_unique<PluginNode>("ros_arm");
    pub_ = node_->handle().advertise<kinova_msgs::PoseVelocity>(velocity_topic_, 1);
    sub_ = node_->handle().subscribe(pose_topic_, 1, &RosArm::on_pose, this);
    wrench_sub_ = node_->handle().subscribe(wrench_topic_, 1, &RosArm::on_wrench, this);
    node_->start_spinning();
    std::unique_lock lock(mutex_);
    if (!cv_.wait_for(lock, std::chrono::duration<double>(startup_timeout_s),
                      [this] { return pose_.has_value() || !pose_fault_.empty(); })) {
      throw ggtwin::InputError("ros_arm: no geometry_msgs/PoseStamped on " + pose_topic_ +
                               " within " + std::to_string(startup_timeout_s) +
                               " s (is the kinova driver running?)");
    }
    if (!pose_fault_.empty()) throw ggtwin::InputError("ros_arm: " + pose_fault_);
  }
  void activate() override {
    master_.start();
    // Zero from the first cycle after the master is seen gone.
    thread_.start(rate_hz_, [this] {
      publish(master_.lost().empty() && fault().empty() ? twist_.get() : ggtwin::Twist::zero());
    });
  }
  void deactivate() override {
    twist_.reset();
    thread_.stop();
    master_.stop();
    publish(ggtwin::Twist::zero());
  }
  void cleanup() override {
    thread_.stop();
    master_.stop();
    sub_.shutdown();
    wrench_sub_.shutdown();
    pub_.shutdown();
    node_.reset();
  }
  ~RosArm() override { cleanup(); }

  [[nodiscard]] Eigen::Isometry3d T_base_tool() const override {
    if (const std::string gone = master_.lost(); !gone.empty()) {
      twist_.reset();
      publish(ggtwin::Twist::zero());
      throw std::runtime_error("ros_arm: " + gone + "; arm commanded to zero");
    }
    std::lock_guard lock(mutex_);
    if (!pose_fault_.empty()) {
      twist_.reset();
      publish(ggtwin::Twist::zero());
      throw std::runtime_error("ros_arm: " + pose_fault_ + "; arm commanded to zero");
    }
    const double age_s = std::chrono::duration<double>(Clock::now() - pose_stamp_).count();
    if (age_s > pose_timeout_s_) {
      // The driver is gone: nothing may move on a stale pose.
      twist_.reset();
      publish(ggtwin::Twist::zero());
      throw std::runtime_error("ros_arm: no tool pose on " + pose_topic_ + " for " +
                               std::to_string(age_s) +
                               " s (kinova driver gone?); arm commanded to zero");
    }
    return *pose_ * T_ee_tool_;
  }
  [[nodiscard]] Eigen::Isometry3d T_base_camera() const override {
    return T_base_tool() * T_tool_camera_;
  }
  // Nothing until a first wrench arrives, or once it is older than pose_timeout_s (a
  // stale force must not stop or excuse a descent; a dead driver ends the run through
  // T_base_tool).
  [[nodiscard]] std::optional<Eigen::Vector3d> tool_force_n() const override {
    std::lock_guard lock(mutex_);
    if (!force_n_) return std::nullopt;
    const double age_s = std::chrono::duration<double>(Clock::now() - force_stamp_).count();
    if (age_s > pose_timeout_s_) return std::nullopt;
    return force_n_;
  }
  void command_twist(const ggtwin::Twist& v) override {
    if (!armed_ || !v.linear_mps.allFinite() || !v.angular_radps.allFinite()) {
      twist_.reset();
      return;
    }
    ggtwin::Twist out;
    out.linear_mps = clip_norm(v.linear_mps, max_linear_mps_);
    out.angular_radps = clip_norm(v.angular_radps, max_angular_radps_);
    twist_.set(out);
  }
  void stop() override {
    twist_.reset();
    publish(ggtwin::Twist::zero());
  }

 private:
  [[nodiscard]] std::string fault() const {
    std::lock_guard lock(mutex_);
    return pose_fault_;
  }
  void publish(const ggtwin::Twist& v) const {
    kinova_msgs::PoseVelocity m;
    m.twist_linear_x = static_cast<float>(v.linear_mps.x());
    m.twist_linear_y = static_cast<float>(v.linear_mps.y());
    m.twist_linear_z = static_cast<float>(v.linear_mps.z());
    m.twist_angular_x = static_cast<float>(v.angular_radps.x());
    m.twist_angular_y = static_cast<float>(v.angular_radps.y());
    m.twist_angular_z = static_cast<float>(v.angular_radps.z());
    if (pub_) pub_.publish(m);
  }
  void on_pose(const geometry_msgs::PoseStampedConstPtr& msg) {
    const auto& q = msg->pose.orientation;
    const auto& t = msg->pose.position;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(t.x, t.y, t.z);
    T.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
    std::lock_guard lock(mutex_);
    if (!pose_fault_.empty()) return;  // the first fault is the one reported
    if (!T.matrix().allFinite()) {
      pose_fault_ = "the tool pose on " + pose_topic_ + " is not finite";
      cv_.notify_all();
      return;
    }
    pose_fault_ = frozen_.update({t.x, t.y, t.z, q.x, q.y, q.z}, twist_.get().linear_mps.norm());
    if (!pose_fault_.empty()) pose_fault_ += " on " + pose_topic_;
    pose_ = T;
    pose_stamp_ = Clock::now();
    cv_.notify_all();
  }
  void on_wrench(const geometry_msgs::WrenchStampedConstPtr& msg) {
    // The driver reports what the arm exerts on its surroundings (the reference
    // controllers read force.z < 0 as pushing into the table): ours is the reaction.
    const auto& f = msg->wrench.force;
    std::lock_guard lock(mutex_);
    force_n_ = -Eigen::Vector3d(f.x, f.y, f.z);
    force_stamp_ = Clock::now();
  }

  ggtwin::ros_bridge::MasterWatch master_;
  std::string velocity_topic_, pose_topic_, wrench_topic_;
  double rate_hz_ = 100.0;
  double pose_timeout_s_ = 0.5;
  bool armed_ = false;
  double max_linear_mps_ = 0.2, max_angular_radps_ = 1.0;
  Eigen::Isometry3d T_ee_tool_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_tool_camera_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<PluginNode> node_;
  ros::Publisher pub_;
  ros::Subscriber sub_, wrench_sub_;
  mutable ggtwin::hw::FreshCommand<ggtwin::Twist> twist_{ggtwin::Twist::zero(), 0.05};
  ggtwin::hw::PeriodicThread thread_;
  // A pose that is not finite or frozen (frozen_reading.h; pose_timeout_s long): the
  // fault, after which only zero is sent. Guarded by mutex_.
  std::string pose_fault_;
  ggtwin::hw::FrozenReadingWatch frozen_{0.5, 0.005};
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<Eigen::Isometry3d> pose_;
  Clock::time_point pose_stamp_{};
  std::optional<Eigen::Vector3d> force_n_;
  Clock::time_point force_stamp_{};
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(
    RosArm, "ros_arm", "arm",
    "Kinova arm via kinova-ros: PoseVelocity at 100 Hz with watchdog, tool_pose, "
    "tool_wrench")
