# ROS1 bridge plugins against a real rosmaster (python3-rosmaster) on a loopback port,
# with stand-in camera and kinova driver nodes built here.
find_program(GGTWIN_ROSMASTER rosmaster)
if(NOT GGTWIN_ROSMASTER)
  message(STATUS "ggtwin: rosmaster not found; ROS bridge tests skipped")
  return()
endif()
foreach(node stand_in_kinova_driver stand_in_camera_node)
  add_executable(${node} ${node}.cc)
  target_link_libraries(${node} PRIVATE ggtwin_ros_common)
  set_target_properties(${node} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests/ros_nodes")
  ggtwin_target_warnings(${node})
  ggtwin_ros_target(${node})
endforeach()

add_executable(hardware_ros_tests ros_graph.cc ros_plugins_test.cc ros_cli_test.cc ros_depth_test.cc
                                  "${PROJECT_SOURCE_DIR}/plugins/ros_camera/ros_depth.cc")
target_include_directories(hardware_ros_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests" "${PROJECT_SOURCE_DIR}/tests/core"
                                                      "${PROJECT_SOURCE_DIR}/tests/hardware_sdk"
                                                      "${PROJECT_SOURCE_DIR}/plugins/ros_camera")
target_link_libraries(hardware_ros_tests PRIVATE GTest::gtest_main ggtwin_ros_common
                                                 nlohmann_json::nlohmann_json)
target_compile_definitions(hardware_ros_tests PRIVATE
  GGTWIN_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}"
  GGTWIN_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}/tests"
  GGTWIN_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins"
  GGTWIN_PLUGIN_OUTPUT_DIR="${GGTWIN_PLUGIN_OUTPUT_DIR}"
  GGTWIN_ROSMASTER="${GGTWIN_ROSMASTER}"
  GGTWIN_ROS_NODE_DIR="${CMAKE_BINARY_DIR}/tests/ros_nodes")
ggtwin_target_warnings(hardware_ros_tests)
ggtwin_ros_target(hardware_ros_tests)
add_dependencies(hardware_ros_tests stand_in_kinova_driver stand_in_camera_node ggtwin
                 ggtwin_plugin_ros_camera ggtwin_plugin_ros_arm ggtwin_plugin_ros_gripper
                 ggtwin_plugin_nearest_surface_detector ggtwin_plugin_open_loop)
if(TARGET ggtwin_plugin_closed_loop)  # the end-to-end attempt prefers the closed loop
  add_dependencies(hardware_ros_tests ggtwin_plugin_closed_loop)
endif()
# One process per suite shares one master: the suites run serially (RUN_SERIAL) so the
# graph tests do not compete for the two cores with each other.
gtest_discover_tests(hardware_ros_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "hardware_ros_tests."
  PROPERTIES ENVIRONMENT "GGTWIN_PLUGIN_PATH=" TIMEOUT 240 RUN_SERIAL TRUE)
