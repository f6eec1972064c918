// Joining the ROS graph from inside ggtwin: one roscpp node per process (anonymous
// name, no SIGINT handler: ggtwin owns the process), created by the first ROS plugin.
// Each plugin spins its own callback queue on its own thread.
#pragma once

#include <ros/callback_queue.h>
#include <ros/node_handle.h>
#include <ros/spinner.h>

#include <atomic>
#include <memory>
#include <string>

#include "ggtwin/hw/periodic_thread.h"

namespace ggtwin::ros_bridge {

// Initialises roscpp once and checks the master answers (ROS_MASTER_URI); throws
// InputError naming the URI when it does not.
void ensure_node(const std::string& plugin);

// A node handle with a private callback queue served by one spinner thread.
class PluginNode {
 public:
  explicit PluginNode(const std::string& plugin);
  PluginNode(const PluginNode&) = delete;
  PluginNode& operator=(const PluginNode&) = delete;
  ~PluginNode();
  ros::NodeHandle& handle() { return *nh_; }
  void start_spinning();

 private:
  ros::CallbackQueue queue_;
  std::unique_ptr<ros::NodeHandle> nh_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

// Asks the master twice a second whether it is still there. Topics already connected
// go on flowing without it, but nothing can reconnect, so a plugin that moves the robot
// stops once it is gone. Owned by a plugin, running while the plugin is active.
class MasterWatch {
 public:
  void start();
  void stop();
  // Empty while the master answers; the reason once it has missed two checks in a row.
  [[nodiscard]] std::string lost() const;

 private:
  hw::PeriodicThread thread_;
  std::atomic<int> missed_{0};
};

// "/<robot>_driver/<suffix>" unless the topic is given.
std::string driver_topic(const std::string& robot, const std::string& suffix);

}  // namespace ggtwin::ros_bridge
