// Starts rosmaster on a free loopback port before any test of this process and joins
// the test process to it; tears both down at the end (the master is killed even when
// tests fail, by the Child destructor).
#include "ros_graph.h"

#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cstdlib>
#include <memory>

#include "ros_test_env.h"
#include "test_paths.h"

namespace ggtwin::test {
namespace {

std::string g_uri;

class RosGraph : public ::testing::Environment {
 public:
  void SetUp() override {
    const int port = free_loopback_port();
    g_uri = "http://127.0.0.1:" + std::to_string(port) + "/";
    const auto home = scratch_dir("ros_home_" + std::to_string(getpid()));
    setenv("ROS_MASTER_URI", g_uri.c_str(), 1);
    setenv("ROS_IP", "127.0.0.1", 1);
    setenv("ROS_HOME", home.c_str(), 1);
    setenv("ROS_LOG_DIR", home.c_str(), 1);
    master_ = std::make_unique<Child>(
        std::vector<std::string>{GGTWIN_ROSMASTER, "--core", "-p", std::to_string(port)},
        home / "rosmaster.log");
    ASSERT_TRUE(eventually([port] { return port_open(port); }, 60.0))
        << "rosmaster did not start: " << master_->output();
    ros::init(std::map<std::string, std::string>{}, "hardware_ros_tests",
              ros::init_options::NoSigintHandler | ros::init_options::AnonymousName);
    ASSERT_TRUE(eventually([] { return ros::master::check(); }, 30.0));
    // Held for the whole suite, so roscpp is not shut down between plugin instances.
    keep_alive_ = std::make_unique<ros::NodeHandle>();
  }
  void TearDown() override {
    keep_alive_.reset();
    ros::shutdown();
    master_.reset();
  }

 private:
  std::unique_ptr<Child> master_;
  std::unique_ptr<ros::NodeHandle> keep_alive_;
};

const auto* const g_env = ::testing::AddGlobalTestEnvironment(new RosGraph);

}  // namespace

const std::string& ros_master_uri() { return g_uri; }
std::filesystem::path ros_node(const std::string& name) {
  return std::filesystem::path(GGTWIN_ROS_NODE_DIR) / name;
}

}  // namespace ggtwin::test
