# Helpers for the ROS1 bridge plugins (linked statically into each): joining the ROS
# graph from inside ggtwin, and the kinova_msgs types kinova-ros speaks (not packaged in
# Debian, so declared here from their public definitions).
include("${CMAKE_CURRENT_LIST_DIR}/GgtwinRos.cmake")
if(NOT GGTWIN_ROS_FOUND)
  return()
endif()
add_library(ggtwin_ros_common STATIC ros_node.cc)
target_include_directories(ggtwin_ros_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(ggtwin_ros_common SYSTEM PUBLIC ${roscpp_INCLUDE_DIRS}
                                                           ${sensor_msgs_INCLUDE_DIRS}
                                                           ${geometry_msgs_INCLUDE_DIRS})
target_link_libraries(ggtwin_ros_common PUBLIC ggtwin::core ggtwin::hw_common ${roscpp_LIBRARIES})
set_target_properties(ggtwin_ros_common PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                   VISIBILITY_INLINES_HIDDEN ON)
ggtwin_target_warnings(ggtwin_ros_common)
ggtwin_ros_target(ggtwin_ros_common)
