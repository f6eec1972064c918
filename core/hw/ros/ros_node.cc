#include "ros_node.h"

#include <ros/init.h>
#include <ros/master.h>

#include <map>
#include <mutex>

#include "ggtwin/error.h"

namespace ggtwin::ros_bridge {

void ensure_node(const std::string& plugin) {
  static std::mutex m;
  std::lock_guard lock(m);
  if (!ros::isInitialized()) {
    ros::init(std::map<std::string, std::string>{}, "ggtwin",
              ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
  }
  if (!ros::master::check()) {
    throw InputError(plugin + ": no ROS master at " + ros::master::getURI() +
                     " (start roscore or set ROS_MASTER_URI)");
  }
}

PluginNode::PluginNode(const std::string& plugin) {
  ensure_node(plugin);
  nh_ = std::make_unique<ros::NodeHandle>();
  nh_->setCallbackQueue(&queue_);
}

PluginNode::~PluginNode() {
  if (spinner_) spinner_->stop();
  spinner_.reset();
  nh_.reset();  // shuts its subscriptions down before the queue goes
  queue_.clear();
}

void PluginNode::start_spinning() {
  if (!spinner_) {
    spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
    spinner_->start();
  }
}

void MasterWatch::start() {
  missed_ = 0;
  thread_.start(2.0, [this] {
    if (ros::master::check()) {
      missed_ = 0;
    } else {
      ++missed_;
    }
  });
}

void MasterWatch::stop() { thread_.stop(); }

std::string MasterWatch::lost() const {
  if (missed_ < 2) return {};
  return "the ROS master at " + ros::master::getURI() + " stopped answering";
}

std::string driver_topic(const std::string& robot, const std::string& suffix) {
  return "/" + robot + "_driver/" + suffix;
}

}  // namespace ggtwin::ros_bridge
