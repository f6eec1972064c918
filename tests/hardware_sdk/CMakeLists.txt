# Real-hardware SDK plugins against stand-in vendor libraries that implement the same C
# functions (librealsense2, the Kinova USB API), loaded by the plugins through dlopen
# exactly as on the robot.
set(fake_dir "${CMAKE_BINARY_DIR}/tests/fakes")
add_library(fake_realsense2 SHARED fake_realsense2.cc)
target_include_directories(fake_realsense2 PRIVATE "${PROJECT_SOURCE_DIR}/plugins/realsense_camera")
target_link_libraries(fake_realsense2 PRIVATE ggtwin::core)
add_library(fake_kinova SHARED fake_kinova.cc)
target_include_directories(fake_kinova PRIVATE "${PROJECT_SOURCE_DIR}/core/hw/kinova_usb")
foreach(fake fake_realsense2 fake_kinova)
  set_target_properties(${fake} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${fake_dir}")
  ggtwin_target_warnings(${fake})
endforeach()

# hardware_sdk_tests: the plugins alone against the stand-in libraries (what the
# sanitizer builds run); hardware_sdk_run_tests: whole runs and the example scenarios,
# which need the ggtwin app and every plugin.
set(plugin_tests kinova_test.cc realsense_camera_test.cc safety_limits_test.cc)
file(GLOB all_tests RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc")
set(run_tests ${all_tests})
list(REMOVE_ITEM run_tests ${plugin_tests})
foreach(suite hardware_sdk_tests hardware_sdk_run_tests)
  if(suite STREQUAL "hardware_sdk_tests")
    add_executable(${suite} ${plugin_tests})
  else()
    add_executable(${suite} ${run_tests})
  endif()
  target_include_directories(${suite} PRIVATE "${PROJECT_SOURCE_DIR}/tests" "${PROJECT_SOURCE_DIR}/tests/core"
                                              "${PROJECT_SOURCE_DIR}/core/hw/kinova_usb")
  target_link_libraries(${suite} PRIVATE GTest::gtest_main ggtwin::core ${CMAKE_DL_LIBS}
                                         nlohmann_json::nlohmann_json)
  target_compile_definitions(${suite} PRIVATE
    GGTWIN_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}"
    GGTWIN_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}/tests"
    GGTWIN_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins"
    GGTWIN_PLUGIN_OUTPUT_DIR="${GGTWIN_PLUGIN_OUTPUT_DIR}"
    GGTWIN_FAKE_RS2="${fake_dir}/libfake_realsense2.so"
    GGTWIN_FAKE_KINOVA="${fake_dir}/libfake_kinova.so")
  ggtwin_target_warnings(${suite})
  add_dependencies(${suite} fake_realsense2 fake_kinova ggtwin_plugin_realsense_camera
                   ggtwin_plugin_kinova_arm ggtwin_plugin_kinova_gripper)
  gtest_discover_tests(${suite} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${suite}."
    PROPERTIES ENVIRONMENT "GGTWIN_PLUGIN_PATH=" TIMEOUT 120)
endforeach()
add_dependencies(hardware_sdk_run_tests ggtwin
                 ggtwin_plugin_kinematic_world ggtwin_plugin_kinematic_arm
                 ggtwin_plugin_kinematic_gripper ggtwin_plugin_file_camera
                 ggtwin_plugin_nearest_surface_detector ggtwin_plugin_open_loop
                 ggtwin_plugin_sim_world ggtwin_plugin_sim_camera ggtwin_plugin_sim_arm
                 ggtwin_plugin_sim_gripper ggtwin_plugin_ggcnn ggtwin_plugin_closed_loop)
foreach(ros_plugin ros_camera ros_arm ros_gripper)
  if(TARGET ggtwin_plugin_${ros_plugin})
    add_dependencies(hardware_sdk_run_tests ggtwin_plugin_${ros_plugin})
  endif()
endforeach()
