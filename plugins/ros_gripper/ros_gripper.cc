// Gripper "ros_gripper": Kinova fingers through the kinova-ros driver: velocities as
// kinova_msgs/FingerPosition on /<robot>_driver/in/finger_velocity (100 Hz, zero once
// a velocity command goes stale), positions from /<robot>_driver/out/finger_position.
// Width targets are tracked with a proportional loop on the measured finger position;
// finger units (0 open .. closed_units) map linearly to the opening.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "ggtwin/error.h"
#include "ggtwin/gripper.h"
#include "ggtwin/hw/periodic_thread.h"
#include "kinova_msgs.h"
#include "ros_node.h"

namespace {

using ggtwin::ros_bridge::PluginNode;
using Clock = std::chrono::steady_clock;

class RosGripper final : public ggtwin::Gripper {
 public:
  void configure(const ggtwin::PluginContext& ctx) override {
    const auto& p = ctx.params;
    const std::string robot = p.get_string(
        "robot", "m1n6s200", "the kinova-ros robot type, which names the driver's topics");
    velocity_topic_ = p.get_string(
        "velocity_topic", ggtwin::ros_bridge::driver_topic(robot, "in/finger_velocity"),
        {"kinova_msgs/FingerPosition velocities go here", "/<robot>_driver/in/finger_velocity"});
    position_topic_ = p.get_string("position_topic",
                                   ggtwin::ros_bridge::driver_topic(robot, "out/finger_position"),
                                   {"kinova_msgs/FingerPosition positions come from here",
                                    "/<robot>_driver/out/finger_position"});
    max_width_m_ = p.get_double("max_width_m", ggtwin::kKg2Geometry.max_opening_m,
                                "the opening with the fingers at 0 units");
    closed_units_ =
        p.get_double("closed_units", 6400.0, "finger position in Kinova units when closed");
    max_rate_mps_ = p.get_double("max_rate_mps", ggtwin::kKg2Geometry.max_speed_mps,
                                 "velocity commands are clipped to this");
    gain_per_s_ = p.get_double("position_gain_per_s", 4.0,
                               "width targets: finger velocity per unit of position error (1/s)");
    rate_hz_ = p.get_double("command_rate_hz", 100.0, "commands published per second");
    position_timeout_s_ =
        p.get_double("position_timeout_s", 0.5, "a finger position older than this stops the run");
    const double startup_timeout_s = p.get_double(
        "startup_timeout_s", 10.0, "configure fails without a first finger position by then");
    for (const char* k : {"max_width_m", "closed_units", "max_rate_mps", "position_gain_per_s",
                          "command_rate_hz", "position_timeout_s", "startup_timeout_s"}) {
      if (!(p.get_double(k, 1.0) > 0.0)) p.fail(k, "must be positive");
    }
    hand_ = ggtwin::read_finger_shape(p, ggtwin::kKg2Geometry);
    hand_.max_opening_m = max_width_m_;
    hand_.max_speed_mps = max_rate_mps_;
    if (p.describing()) return;  // describe mode: no ROS node
    node_ = std::make_unique<PluginNode>("ros_gripper");
    pub_ = node_->handle().advertise<kinova_msgs::FingerPosition>(velocity_topic_, 1);
    sub_ = node_->handle().subscribe(position_topic_, 1, &RosGripper::on_position, this);
    node_->start_spinning();
    std::unique_lock lock(mutex_);
    if (!cv_.wait_for(lock, std::chrono::duration<double>(startup_timeout_s),
                      [this] { return units_.has_value(); })) {
      throw ggtwin::InputError("ros_gripper: no kinova_msgs/FingerPosition on " + position_topic_ +
                               " within " + std::to_string(startup_timeout_s) +
                               " s (is the kinova driver running?)");
    }
  }
  void activate() override {
    thread_.start(rate_hz_, [this] { tick(); });
  }
  void deactivate() override {
    thread_.stop();
    publish(0.0);
  }
  void cleanup() override {
    thread_.stop();
    sub_.shutdown();
    pub_.shutdown();
    node_.reset();
  }
  ~RosGripper() override { cleanup(); }

  [[nodiscard]] ggtwin::GripperState state() const override {
    std::lock_guard lock(mutex_);
    const double age_s = std::chrono::duration<double>(Clock::now() - stamp_).count();
    if (age_s > position_timeout_s_) {
      throw std::runtime_error("ros_gripper: no finger position on " + position_topic_ + " for " +
                               std::to_string(age_s) + " s (kinova driver gone?)");
    }
    ggtwin::GripperState g;
    g.max_width_m = max_width_m_;
    g.width_m = std::clamp(max_width_m_ * (1.0 - *units_ / closed_units_), 0.0, max_width_m_);
    return g;
  }
  [[nodiscard]] ggtwin::GripperGeometry geometry() const override { return hand_; }
  void command_velocity(double width_rate_mps) override {
    const double rate = std::clamp(width_rate_mps, -max_rate_mps_, max_rate_mps_);
    {
      std::lock_guard lock(mutex_);
      target_units_.reset();
    }
    velocity_.set(-rate / max_width_m_ * closed_units_);
  }
  void command_width(double width_m, double /*force_limit_n*/) override {
    const double w = std::clamp(width_m, 0.0, max_width_m_);
    std::lock_guard lock(mutex_);
    target_units_ = (1.0 - w / max_width_m_) * closed_units_;
  }

 private:
  void tick() {
    double units_per_s = 0.0;
    {
      std::lock_guard lock(mutex_);
      if (target_units_ && units_) units_per_s = gain_per_s_ * (*target_units_ - *units_);
    }
    if (units_per_s == 0.0) units_per_s = velocity_.get();
    const double max_units = max_rate_mps_ / max_width_m_ * closed_units_;
    publish(std::clamp(units_per_s, -max_units, max_units));
  }
  void publish(double units_per_s) {
    kinova_msgs::FingerPosition m;
    m.finger1 = static_cast<float>(units_per_s);
    m.finger2 = static_cast<float>(units_per_s);
    if (pub_) pub_.publish(m);
  }
  void on_position(const kinova_msgs::FingerPosition::ConstPtr& msg) {
    std::lock_guard lock(mutex_);
    units_ = msg->finger1;
    stamp_ = Clock::now();
    cv_.notify_all();
  }

  std::string velocity_topic_, position_topic_;
  ggtwin::GripperGeometry hand_ = ggtwin::kKg2Geometry;
  double max_width_m_ = hand_.max_opening_m, closed_units_ = 6400.0,
         max_rate_mps_ = hand_.max_speed_mps, gain_per_s_ = 4.0;
  double rate_hz_ = 100.0, position_timeout_s_ = 0.5;
  std::unique_ptr<PluginNode> node_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
  ggtwin::hw::FreshCommand<double> velocity_{0.0, 0.05};
  ggtwin::hw::PeriodicThread thread_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<double> units_;
  std::optional<double> target_units_;
  Clock::time_point stamp_{};
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(RosGripper, "ros_gripper", "gripper",
                       "Kinova fingers via kinova-ros: finger_velocity out, finger_position in")
