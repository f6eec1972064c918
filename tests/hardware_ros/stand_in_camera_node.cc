// A stand-in depth camera node on realsense2_camera's default topics
// (/camera/depth/image_rect_raw 16UC1 mm + /camera/depth/camera_info) at rate=HZ.
// It plays depth frames rendered for where the camera is: it follows the arm's
// /<robot>_driver/out/tool_pose and ray-casts a table (z = 0) with one box on it
// (box_x, box_y centre, box_sx, box_sy size, box_h height, m; tall enough that its top is nearer
// than the tilted view's nearest table edge), so a closed loop sees the scene move as it would.
// Camera in the tool frame as robots/mico_kg2.urdf.
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <Eigen/Geometry>
#include <cmath>
#include <mutex>
#include <optional>

#include "stand_in_args.h"

namespace {

std::mutex g_mutex;
std::optional<Eigen::Isometry3d> g_T_base_tool;

void on_pose(const geometry_msgs::PoseStamped::ConstPtr& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(m->pose.position.x, m->pose.position.y, m->pose.position.z);
  T.linear() = Eigen::Quaterniond(m->pose.orientation.w, m->pose.orientation.x,
                                  m->pose.orientation.y, m->pose.orientation.z)
                   .normalized()
                   .toRotationMatrix();
  std::lock_guard lock(g_mutex);
  g_T_base_tool = T;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "stand_in_camera");
  const ggtwin::test::Args a(argc, argv);
  const int w = 320, h = 240;  // the SR300 at half resolution keeps the test light
  const double fx = 472.95 / 2, fy = 472.95 / 2, cx = 310.21 / 2, cy = 245.26 / 2;
  const double bx = a.num("box_x", 0.03), by = a.num("box_y", 0.02);
  const double sx = a.num("box_sx", 0.03), sy = a.num("box_sy", 0.10), bh = a.num("box_h", 0.10);
  Eigen::Isometry3d T_tool_camera = Eigen::Isometry3d::Identity();
  T_tool_camera.translation() = Eigen::Vector3d(0.0, 0.0373992004, -0.08);
  T_tool_camera.linear() =
      Eigen::AngleAxisd(14.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();

  ros::NodeHandle nh;
  auto image_pub = nh.advertise<sensor_msgs::Image>("/camera/depth/image_rect_raw", 1);
  auto info_pub = nh.advertise<sensor_msgs::CameraInfo>("/camera/depth/camera_info", 1);
  auto pose_sub =
      nh.subscribe("/" + a.str("robot", "m1n6s200") + "_driver/out/tool_pose", 1, on_pose);
  sensor_msgs::CameraInfo info;
  info.width = w;
  info.height = h;
  info.distortion_model = "plumb_bob";
  info.D = {0.0, 0.0, 0.0, 0.0, 0.0};
  info.K = {fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0};
  info.header.frame_id = "camera_depth_optical_frame";
  ros::WallRate rate(a.num("rate", 30.0));
  while (ros::ok()) {
    ros::spinOnce();
    std::optional<Eigen::Isometry3d> T_base_tool;
    {
      std::lock_guard lock(g_mutex);
      T_base_tool = g_T_base_tool;
    }
    info.header.stamp = ros::Time::now();
    info_pub.publish(info);
    if (T_base_tool) {
      const Eigen::Isometry3d T = *T_base_tool * T_tool_camera;
      sensor_msgs::Image img;
      img.header = info.header;
      img.width = w;
      img.height = h;
      img.encoding = "16UC1";
      img.is_bigendian = 0;
      img.step = w * 2;
      img.data.assign(static_cast<std::size_t>(img.step) * h, 0);
      const Eigen::Vector3d o = T.translation();
      for (int v = 0; v < h; ++v) {
        for (int u = 0; u < w; ++u) {
          // Ray with unit optical-axis component, so the hit's t is the depth.
          const Eigen::Vector3d d = T.linear() * Eigen::Vector3d((u - cx) / fx, (v - cy) / fy, 1.0);
          if (d.z() >= -1e-9) continue;
          double t = (bh - o.z()) / d.z();
          const Eigen::Vector3d p = o + t * d;
          if (std::abs(p.x() - bx) > sx / 2 || std::abs(p.y() - by) > sy / 2) t = -o.z() / d.z();
          const auto mm =
              static_cast<std::uint16_t>(std::lround(std::clamp(t, 0.0, 60.0) * 1000.0));
          const std::size_t i =
              static_cast<std::size_t>(v) * img.step + static_cast<std::size_t>(u) * 2;
          img.data[i] = static_cast<std::uint8_t>(mm & 0xff);
          img.data[i + 1] = static_cast<std::uint8_t>(mm >> 8);
        }
      }
      image_pub.publish(img);
    }
    rate.sleep();
  }
  return 0;
}
