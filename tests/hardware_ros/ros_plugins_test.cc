// The ROS bridge plugins in this process against the stand-in nodes.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "ggtwin/arm.h"
#include "ggtwin/depth_camera.h"
#include "ggtwin/error.h"
#include "ggtwin/gripper.h"
#include "hw_test_util.h"
#include "kinova_msgs.h"
#include "ros_graph.h"
#include "ros_test_env.h"
#include "support/arm_until_stopped.h"
#include "test_paths.h"

namespace ggtwin {
namespace {

using test::Child;
using test::eventually;
using test::PluginUnderTest;

// The MD5 the ROS tools give a message: of its fields, "type name" per line.
std::string ros_md5(std::string definition) {
  while (!definition.empty() && definition.back() == '\n') definition.pop_back();
  const auto file = test::scratch_dir("md5") / "def.txt";
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    std::fputs(definition.c_str(), f);
    std::fclose(f);
  }
  std::FILE* p = popen(("md5sum " + file.string()).c_str(), "r");
  char buf[33] = {};
  const std::size_t n = std::fread(buf, 1, 32, p);
  pclose(p);
  return std::string(buf, n);
}

TEST(KinovaMsgs, Md5SumsAreTheOnesRosComputesFromTheDefinitions) {
  using namespace ros::message_traits;
  EXPECT_EQ(ros_md5(Definition<kinova_msgs::PoseVelocity>::value()),
            MD5Sum<kinova_msgs::PoseVelocity>::value());
  EXPECT_EQ(ros_md5(Definition<kinova_msgs::FingerPosition>::value()),
            MD5Sum<kinova_msgs::FingerPosition>::value());
  EXPECT_STREQ(DataType<kinova_msgs::PoseVelocity>::value(), "kinova_msgs/PoseVelocity");
}

// `args`: more key=value arguments of the stand-in (see stand_in_kinova_driver.cc).
std::unique_ptr<Child> start_driver(const std::string& name, const std::filesystem::path& log,
                                    const std::vector<std::string>& args = {}) {
  std::vector<std::string> argv{test::ros_node("stand_in_kinova_driver").string(),
                                "log=" + log.string(), "__name:=driver_" + name};
  argv.insert(argv.end(), args.begin(), args.end());
  return std::make_unique<Child>(argv, log.string() + ".out");
}

std::unique_ptr<Child> start_camera(const std::string& name, const std::filesystem::path& dir) {
  return std::make_unique<Child>(
      std::vector<std::string>{test::ros_node("stand_in_camera_node").string(),
                               "__name:=camera_" + name},
      dir / "camera.out");
}

TEST(RosCamera, ReadsTheDepthTopicAndEndsTheRunWhenItStops) {
  const auto dir = test::scratch_dir("ros_camera");
  auto driver = start_driver("cam", dir / "twists.txt");
  auto camera = start_camera("cam", dir);
  PluginUnderTest cam("ros_camera", PluginKind::camera);
  cam.configure("startup_timeout_s: 60\nframe_timeout_s: 0.5\n");
  cam.managed->activate();
  auto& c = cam.as<DepthCamera>();
  EXPECT_NEAR(c.intrinsics().fx, 472.95 / 2, 1e-6);
  EXPECT_EQ(c.intrinsics().width, 320);
  std::optional<DepthFrame> f;
  ASSERT_TRUE(eventually([&] { return (f = c.grab()).has_value(); }, 60.0));
  // Camera 0.45 + 0.08 m above the table, looking down 14 deg off vertical; a box 5 cm
  // tall under it: every pixel sees table or box at 0.4 .. 0.7 m.
  int valid = 0;
  float nearest = 10.0f;
  for (float d : f->image.depth_m) {
    if (DepthImage::valid(d)) {
      ++valid;
      nearest = std::min(nearest, d);
      ASSERT_GT(d, 0.35f);
      ASSERT_LT(d, 0.8f);
    }
  }
  EXPECT_EQ(valid, 320 * 240);
  EXPECT_LT(nearest, 0.52f);  // the box top
  camera.reset();             // the camera node dies
  std::string reason;
  EXPECT_TRUE(eventually(
      [&] {
        try {
          (void)c.grab();
        } catch (const std::runtime_error& e) {
          reason = e.what();
        }
        return !reason.empty();
      },
      30.0));
  EXPECT_NE(reason.find("no depth image on /camera/depth/image_rect_raw"), std::string::npos)
      << reason;
}

Twist forward(double vx) {
  Twist v;
  v.linear_mps = Eigen::Vector3d(vx, 0.0, 0.0);
  return v;
}

TEST(RosArm, StreamsAt100HzWithAWatchdogAndStopsWhenTheDriverGoes) {
  const auto dir = test::scratch_dir("ros_arm");
  const auto log = dir / "twists.txt";
  auto driver = start_driver("arm", log);
  PluginUnderTest arm("ros_arm", PluginKind::arm);
  arm.configure("armed: true\nstartup_timeout_s: 60\npose_timeout_s: 0.5\n");
  arm.managed->activate();
  auto& a = arm.as<Arm>();
  const double x0 = a.T_base_tool().translation().x();
  EXPECT_NEAR(a.T_base_tool().translation().z(), 0.45, 1e-6);
  // Keep commanding until the driver has moved the tool.
  ASSERT_TRUE(eventually(
      [&] {
        a.command_twist(forward(0.1));
        return a.T_base_tool().translation().x() > x0 + 0.005;
      },
      60.0));
  // Silence: the watchdog turns the stream to zeros (>= 10 after the last motion).
  ASSERT_TRUE(eventually(
      [&] {
        const auto t = test::read_twist_log(log);
        int zeros_after = 0;
        for (auto it = t.rbegin(); it != t.rend() && it->zero(); ++it) ++zeros_after;
        return zeros_after >= 10;
      },
      30.0));
  const auto twists = test::read_twist_log(log);
  int moving = 0;
  for (const auto& t : twists) moving += t.zero() ? 0 : 1;
  EXPECT_GT(moving, 0);
  for (const auto& t : twists) {
    if (!t.zero()) {
      EXPECT_NEAR(t.v[0], 0.1, 1e-6);
    }
  }
  // The driver dies: the next pose read stops the arm and ends the run with the reason.
  driver.reset();
  std::string reason;
  EXPECT_TRUE(eventually(
      [&] {
        try {
          (void)a.T_base_tool();
        } catch (const std::runtime_error& e) {
          reason = e.what();
        }
        return !reason.empty();
      },
      30.0));
  EXPECT_NE(reason.find("no tool pose on /m1n6s200_driver/out/tool_pose"), std::string::npos)
      << reason;
  EXPECT_NE(reason.find("commanded to zero"), std::string::npos);
}

// The driver's pose goes bad 5 s after it starts: the arm stops and the run ends with
// the reason; what the driver is sent from then on is zero.
void expect_pose_fault_stops_the_arm(const std::string& fault, const std::string& reason_part) {
  const auto dir = test::scratch_dir("ros_arm_" + fault.substr(0, fault.find(':')));
  const auto log = dir / "twists.txt";
  auto driver = start_driver(fault.substr(0, fault.find(':')), log, {"pose_fault=" + fault});
  PluginUnderTest arm("ros_arm", PluginKind::arm);
  arm.configure("armed: true\nstartup_timeout_s: 60\npose_timeout_s: 0.5\n");
  arm.managed->activate();
  const std::string reason = test::move_arm_until_it_stops(arm.as<Arm>(), 0.05, 60.0);
  EXPECT_NE(reason.find(reason_part), std::string::npos) << reason;
  EXPECT_NE(reason.find("commanded to zero"), std::string::npos) << reason;
  const double stopped_at_s = test::wall_now_s();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto twists = test::read_twist_log(log);
  ASSERT_FALSE(twists.empty());
  EXPECT_TRUE(twists.back().zero());
  for (const auto& t : twists) {
    if (t.wall_s > stopped_at_s + 0.05) {
      EXPECT_TRUE(t.zero()) << "moving at " << t.wall_s;
    }
  }
}

TEST(RosArm, ANonFiniteToolPoseStopsTheArmAndEndsTheRunWithTheReason) {
  expect_pose_fault_stops_the_arm("nan:500", "is not finite");
}

TEST(RosArm, AFrozenToolPoseStopsTheArmAndEndsTheRunWithTheReason) {
  expect_pose_fault_stops_the_arm("freeze:500", "frozen reading");
}

TEST(RosArm, SendsOnlyZeroUntilArmed) {
  const auto dir = test::scratch_dir("ros_arm_unarmed");
  const auto log = dir / "twists.txt";
  auto driver = start_driver("unarmed", log);
  PluginUnderTest arm("ros_arm", PluginKind::arm);
  arm.configure("startup_timeout_s: 60\n");
  arm.managed->activate();
  auto& a = arm.as<Arm>();
  ASSERT_TRUE(eventually(
      [&] {
        a.command_twist(forward(0.1));
        return test::read_twist_log(log).size() >= 20;
      },
      60.0));
  for (const auto& t : test::read_twist_log(log)) EXPECT_TRUE(t.zero());
}

TEST(RosArm, ReadsTheToolWrenchAsTheForceOnTheTool) {
  const auto dir = test::scratch_dir("ros_arm_wrench");
  // The tool starts 1 cm above the stand-in's table (a 500 N/m spring below it).
  const double table_z_m = 0.44;
  auto driver =
      start_driver("wrench", dir / "twists.txt", {"table_z=" + std::to_string(table_z_m)});
  PluginUnderTest arm("ros_arm", PluginKind::arm);
  arm.configure("armed: true\nstartup_timeout_s: 60\npose_timeout_s: 0.5\n");
  arm.managed->activate();
  auto& a = arm.as<Arm>();
  // Above the table: a wrench arrives and it is zero.
  std::optional<Eigen::Vector3d> f;
  ASSERT_TRUE(eventually([&] { return (f = a.tool_force_n()).has_value(); }, 30.0));
  EXPECT_LT(f->norm(), 1e-9);
  // A driver that does not publish the wrench: no force, not zero force. The second arm
  // is active, so connected to the driver (activation waits for its first pose), and
  // still has none after 30 of the driver's pose and wrench periods.
  {
    PluginUnderTest silent("ros_arm", PluginKind::arm);
    silent.configure("startup_timeout_s: 60\nwrench_topic: /no_such_driver/out/tool_wrench\n");
    silent.managed->activate();
    const Eigen::Vector3d p_silent = silent.as<Arm>().T_base_tool().translation();
    EXPECT_TRUE(p_silent.isApprox(a.T_base_tool().translation(), 1e-3)) << p_silent.transpose();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_TRUE(a.tool_force_n().has_value()) << "the driver's own wrench stopped";
    EXPECT_FALSE(silent.as<Arm>().tool_force_n().has_value());
    silent.managed->deactivate();
    silent.managed->cleanup();
  }
  // Down into the table: the table pushes the tool up (the driver's force.z < 0).
  Twist down;
  down.linear_mps = Eigen::Vector3d(0.0, 0.0, -0.1);
  ASSERT_TRUE(eventually(
      [&] {
        a.command_twist(down);
        f = a.tool_force_n();
        return f && f->z() > 2.0;
      },
      30.0));
  a.stop();
  // At rest: the force is the spring's at the pose the driver reports.
  ASSERT_TRUE(eventually(
      [&] {
        f = a.tool_force_n();
        const double z_m = a.T_base_tool().translation().z();
        return f && std::abs(f->z() - 500.0 * (table_z_m - z_m)) < 0.01;
      },
      10.0));
  EXPECT_GT(f->z(), 2.0);
  EXPECT_LT(f->head<2>().norm(), 1e-9);
  // The driver goes: the last wrench goes stale and is no longer reported.
  driver.reset();
  EXPECT_TRUE(eventually([&] { return !a.tool_force_n().has_value(); }, 30.0));
}

TEST(RosGripper, TracksAWidthThroughTheDriver) {
  const auto dir = test::scratch_dir("ros_gripper");
  auto driver = start_driver("gripper", dir / "twists.txt");
  PluginUnderTest gripper("ros_gripper", PluginKind::gripper);
  gripper.configure("startup_timeout_s: 60\nmax_width_m: 0.08\n");
  gripper.managed->activate();
  auto& g = gripper.as<Gripper>();
  EXPECT_NEAR(g.state().width_m, 0.08, 1e-6);
  g.command_width(0.02, 10.0);
  EXPECT_TRUE(eventually([&] { return std::abs(g.state().width_m - 0.02) < 0.003; }, 60.0));
}

}  // namespace
}  // namespace ggtwin
