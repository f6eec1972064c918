// A stand-in for the kinova-ros driver node: takes kinova_msgs/PoseVelocity on
// /<robot>_driver/in/cartesian_velocity and finger velocities on in/finger_velocity,
// integrates each message for one 10 ms control period (as the real arm applies each
// point), and publishes out/tool_pose, out/finger_position and out/tool_wrench at 100 Hz.
// The wrench is a table at z = table_z pushing the tool up like a 500 N/m spring once it
// is below, in the driver's convention (the force the arm exerts: force.z < 0 there).
// Every velocity message is logged (wall time and the six values) to log=FILE.
// Arguments: robot=NAME log=FILE x=.. y=.. z=.. (start position; tool pointing down)
// table_z=.. (m, default 0). A failing pose: pose_fault=nan:N (from the N-th published
// pose on, position.x is NaN) or pose_fault=freeze:N (from then on the published pose
// stays what it was while the arm moves on).
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/ros.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "kinova_msgs.h"
#include "stand_in_args.h"

namespace {

std::mutex g_mutex;
Eigen::Isometry3d g_T_base_ee = Eigen::Isometry3d::Identity();
double g_fingers = 0.0;
FILE* g_log = nullptr;

void on_velocity(const kinova_msgs::PoseVelocity::ConstPtr& m) {
  std::lock_guard lock(g_mutex);
  const double dt = 0.01;
  g_T_base_ee.translation() +=
      Eigen::Vector3d(m->twist_linear_x, m->twist_linear_y, m->twist_linear_z) * dt;
  const Eigen::Vector3d w(m->twist_angular_x, m->twist_angular_y, m->twist_angular_z);
  if (w.norm() > 0.0) {
    g_T_base_ee.linear() =
        (Eigen::AngleAxisd(w.norm() * dt, w.normalized()) * g_T_base_ee.linear()).eval();
  }
  if (g_log != nullptr) {
    std::fprintf(g_log, "%.6f %g %g %g %g %g %g\n", ros::WallTime::now().toSec(), m->twist_linear_x,
                 m->twist_linear_y, m->twist_linear_z, m->twist_angular_x, m->twist_angular_y,
                 m->twist_angular_z);
    std::fflush(g_log);
  }
}

void on_finger_velocity(const kinova_msgs::FingerPosition::ConstPtr& m) {
  std::lock_guard lock(g_mutex);
  g_fingers = std::clamp(g_fingers + m->finger1 * 0.01, 0.0, 6400.0);
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "stand_in_kinova_driver");
  const ggtwin::test::Args args(argc, argv);
  const std::string robot = args.str("robot", "m1n6s200");
  const std::string log = args.str("log", "");
  const double table_z_m = args.num("table_z", 0.0);
  const double table_stiffness_npm = 500.0;
  if (!log.empty()) g_log = std::fopen(log.c_str(), "w");
  g_T_base_ee.translation() =
      Eigen::Vector3d(args.num("x", 0.0), args.num("y", 0.0), args.num("z", 0.45));
  g_T_base_ee.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  ros::NodeHandle nh;
  const std::string ns = "/" + robot + "_driver/";
  auto pose_pub = nh.advertise<geometry_msgs::PoseStamped>(ns + "out/tool_pose", 1);
  auto finger_pub = nh.advertise<kinova_msgs::FingerPosition>(ns + "out/finger_position", 1);
  auto wrench_pub = nh.advertise<geometry_msgs::WrenchStamped>(ns + "out/tool_wrench", 1);
  auto vel_sub = nh.subscribe(ns + "in/cartesian_velocity", 10, on_velocity);
  auto finger_sub = nh.subscribe(ns + "in/finger_velocity", 10, on_finger_velocity);
  const std::string pose_fault = args.str("pose_fault", "");
  const auto colon = pose_fault.find(':');
  const std::string fault_kind = pose_fault.substr(0, colon);
  const long fault_at = colon == std::string::npos ? -1 : std::atol(pose_fault.c_str() + colon + 1);
  long published = 0;
  geometry_msgs::PoseStamped frozen_pose;
  ros::WallRate rate(100.0);
  while (ros::ok()) {
    ros::spinOnce();
    geometry_msgs::PoseStamped pose;
    kinova_msgs::FingerPosition fingers;
    geometry_msgs::WrenchStamped wrench;
    {
      std::lock_guard lock(g_mutex);
      pose.header.stamp = ros::Time::now();
      pose.header.frame_id = robot + "_link_base";
      const Eigen::Vector3d t = g_T_base_ee.translation();
      const Eigen::Quaterniond q(g_T_base_ee.linear());
      pose.pose.position.x = t.x();
      pose.pose.position.y = t.y();
      pose.pose.position.z = t.z();
      pose.pose.orientation.w = q.w();
      pose.pose.orientation.x = q.x();
      pose.pose.orientation.y = q.y();
      pose.pose.orientation.z = q.z();
      fingers.finger1 = fingers.finger2 = static_cast<float>(g_fingers);
      wrench.header = pose.header;
      const double push_up_n = table_stiffness_npm * std::max(0.0, table_z_m - t.z());
      wrench.wrench.force.z = -push_up_n;
    }
    ++published;
    const bool faulty = fault_at >= 0 && published >= fault_at;
    if (faulty && fault_kind == "nan") pose.pose.position.x = std::nan("");
    if (faulty && fault_kind == "freeze") {
      if (published == fault_at) frozen_pose = pose;
      pose.pose = frozen_pose.pose;
    }
    pose_pub.publish(pose);
    finger_pub.publish(fingers);
    wrench_pub.publish(wrench);
    rate.sleep();
  }
  if (g_log != nullptr) std::fclose(g_log);
  return 0;
}
