// Camera "ros_camera": depth from a ROS1 camera driver (realsense2_camera's default
// topics unless configured): sensor_msgs/Image (16UC1 mm or 32FC1 m) with its
// sensor_msgs/CameraInfo. A stream that stops ends the run with the reason.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "ggtwin/depth_camera.h"
#include "ggtwin/error.h"
#include "ros_depth.h"
#include "ros_node.h"

namespace {

using ggtwin::ros_bridge::PluginNode;

class RosCamera final : public ggtwin::DepthCamera {
 public:
  void configure(const ggtwin::PluginContext& ctx) override {
    const auto& p = ctx.params;
    depth_topic_ = p.get_string("depth_topic", "/camera/depth/image_rect_raw",
                                "sensor_msgs/Image depth comes from here (16UC1 or 32FC1)");
    info_topic_ = p.get_string("info_topic", "/camera/depth/camera_info",
                               "sensor_msgs/CameraInfo of the depth comes from here");
    unit_m_ = p.get_double("depth_unit_m", 0.001, "metres per unit of a 16UC1 image");
    const double startup_timeout_s =
        p.get_double("startup_timeout_s", 10.0, "configure fails without the camera info by then");
    frame_timeout_s_ =
        p.get_double("frame_timeout_s", 0.5, "a run fails when no new image came for this long");
    if (!(unit_m_ > 0.0)) p.fail("depth_unit_m", "must be positive");
    if (!(startup_timeout_s > 0.0)) p.fail("startup_timeout_s", "must be positive");
    if (!(frame_timeout_s_ > 0.0)) p.fail("frame_timeout_s", "must be positive");
    clock_ = ctx.clock;
    if (p.describing()) return;  // describe mode: no ROS node
    node_ = std::make_unique<PluginNode>("ros_camera");
    info_sub_ = node_->handle().subscribe(info_topic_, 1, &RosCamera::on_info, this);
    image_sub_ = node_->handle().subscribe(depth_topic_, 2, &RosCamera::on_image, this);
    node_->start_spinning();
    // The intrinsics are needed before the first grab.
    std::unique_lock lock(mutex_);
    const bool got = cv_.wait_for(lock, std::chrono::duration<double>(startup_timeout_s),
                                  [this] { return intrinsics_.has_value() || !error_.empty(); });
    if (!error_.empty()) throw ggtwin::InputError(error_);
    if (!got) {
      throw ggtwin::InputError("ros_camera: no sensor_msgs/CameraInfo on " + info_topic_ +
                               " within " + std::to_string(startup_timeout_s) +
                               " s (is the camera driver running?)");
    }
  }
  void activate() override {
    std::lock_guard lock(mutex_);
    last_image_s_ = clock_->now_s();
  }
  void cleanup() override {
    image_sub_.shutdown();
    info_sub_.shutdown();
    node_.reset();
  }
  ~RosCamera() override { cleanup(); }

  [[nodiscard]] ggtwin::CameraIntrinsics intrinsics() const override {
    std::lock_guard lock(mutex_);
    return intrinsics_.value_or(ggtwin::CameraIntrinsics{});
  }
  void set_mount_pose(const Eigen::Isometry3d& T_base_camera) override {
    std::lock_guard lock(mutex_);
    T_base_camera_ = T_base_camera;
  }

  std::optional<ggtwin::DepthFrame> grab() override {
    sensor_msgs::ImageConstPtr msg;
    ggtwin::DepthFrame f;
    const double now_s = clock_->now_s();
    {
      std::lock_guard lock(mutex_);
      if (!error_.empty()) throw std::runtime_error(error_);
      msg.swap(pending_);
      if (!msg) {
        if (now_s - last_image_s_ > frame_timeout_s_) {
          throw std::runtime_error("ros_camera: no depth image on " + depth_topic_ + " for " +
                                   std::to_string(now_s - last_image_s_) +
                                   " s (camera node gone?)");
        }
        return std::nullopt;
      }
      last_image_s_ = now_s;
      f.intrinsics = *intrinsics_;
      f.T_base_camera = T_base_camera_;
    }
    f.image = ggtwin::ros_bridge::depth_from_image(*msg, unit_m_);
    if (f.image.width != f.intrinsics.width || f.image.height != f.intrinsics.height) {
      throw ggtwin::InputError("ros_camera: image is " + std::to_string(f.image.width) + "x" +
                               std::to_string(f.image.height) + " but camera_info says " +
                               std::to_string(f.intrinsics.width) + "x" +
                               std::to_string(f.intrinsics.height));
    }
    f.stamp_s = now_s;
    f.sequence = sequence_++;
    return f;
  }

 private:
  void on_info(const sensor_msgs::CameraInfoConstPtr& info) {
    std::lock_guard lock(mutex_);
    try {
      intrinsics_ = ggtwin::ros_bridge::intrinsics_from_info(*info);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
    cv_.notify_all();
  }
  void on_image(const sensor_msgs::ImageConstPtr& msg) {
    std::lock_guard lock(mutex_);
    pending_ = msg;  // only the newest matters
  }

  std::string depth_topic_, info_topic_;
  double unit_m_ = 0.001;
  double frame_timeout_s_ = 0.5;
  const ggtwin::Clock* clock_ = nullptr;
  std::unique_ptr<PluginNode> node_;
  ros::Subscriber info_sub_, image_sub_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<ggtwin::CameraIntrinsics> intrinsics_;
  std::string error_;
  sensor_msgs::ImageConstPtr pending_;
  double last_image_s_ = 0.0;
  std::uint64_t sequence_ = 0;
  Eigen::Isometry3d T_base_camera_ = Eigen::Isometry3d::Identity();
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(RosCamera, "ros_camera", "camera",
                       "depth from ROS1 sensor_msgs/Image + CameraInfo (realsense2_camera topics)")
