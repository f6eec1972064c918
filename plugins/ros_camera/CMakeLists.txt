include("${CMAKE_CURRENT_LIST_DIR}/../ros_common/GgtwinRos.cmake")
if(GGTWIN_ROS_FOUND)
  ggtwin_add_ros_plugin(ros_camera SOURCES ros_camera.cc ros_depth.cc)
endif()
