// The suite's ROS graph (see ros_graph.cc): the master's URI and a scratch folder.
#pragma once

#include <filesystem>
#include <string>

namespace ggtwin::test {

const std::string& ros_master_uri();
std::filesystem::path ros_node(const std::string& name);

}  // namespace ggtwin::test
