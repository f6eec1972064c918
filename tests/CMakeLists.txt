find_package(GTest REQUIRED)
include(GoogleTest)

# ggtwin_add_test_suite(NAME DIR LIBRARIES... [PATTERNS GLOB...] [EXCLUDE GLOB...]):
# one GoogleTest executable from DIR/GLOB (default *_test.cc), less what EXCLUDE matches.
function(ggtwin_add_test_suite name dir)
  cmake_parse_arguments(PARSE_ARGV 2 SUITE "" "" "PATTERNS;EXCLUDE")
  if(NOT SUITE_PATTERNS)
    set(SUITE_PATTERNS "*_test.cc")
  endif()
  set(sources)
  foreach(pattern ${SUITE_PATTERNS})
    file(GLOB found CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${pattern}")
    list(APPEND sources ${found})
  endforeach()
  foreach(pattern ${SUITE_EXCLUDE})
    file(GLOB excluded CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${pattern}")
    if(excluded)
      list(REMOVE_ITEM sources ${excluded})
    endif()
  endforeach()
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${SUITE_UNPARSED_ARGUMENTS})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${name} PRIVATE
    GGTWIN_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}"
    GGTWIN_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  ggtwin_target_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${name}."
    PROPERTIES ENVIRONMENT "GGTWIN_PLUGIN_PATH=;OMP_NUM_THREADS=2")
endfunction()

add_subdirectory(core)
# ggtwin_core_tests: the core library with the loader tests' own plugins (what the
# sanitizer builds run); ggtwin_app_tests: the ggtwin app (*_cli_test.cc) and the real
# plugins of the build tree (*_plugins_test.cc).
ggtwin_add_test_suite(ggtwin_core_tests core ggtwin::core
                      EXCLUDE "*_cli_test.cc" "*_plugins_test.cc")
ggtwin_add_test_suite(ggtwin_app_tests core ggtwin::core
                      PATTERNS "*_cli_test.cc" "*_plugins_test.cc")
get_property(ggtwin_plugin_targets GLOBAL PROPERTY GGTWIN_PLUGIN_TARGETS)
foreach(suite ggtwin_core_tests ggtwin_app_tests)
  target_compile_definitions(${suite} PRIVATE GGTWIN_TEST_PLUGIN_DIR="${GGTWIN_TEST_PLUGIN_DIR}")
  target_link_libraries(${suite} PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(${suite} ${GGTWIN_TEST_PLUGIN_TARGETS})
endforeach()
add_dependencies(ggtwin_app_tests ggtwin ${ggtwin_plugin_targets})

# The layering (apps -> plugins -> sim -> core): no include runs back up.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME layering.IncludesRunDownTheLayers
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME layering.TheCheckCatchesEachKindOfViolation
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.py
                 --self-test)

# Out of tree: this build installed once into a scratch prefix (the fixture), then
# folders built against that prefix alone with find_package(ggtwin) and used with the
# installed ggtwin: a plugin that loads (out_of_tree_plugin), and the walk of
# docs/writing-a-gripper.md, a new hand with its own twin plugin checked and run in
# static_household (out_of_tree_gripper).
set(GGTWIN_TEST_PREFIX "${CMAKE_BINARY_DIR}/tests/installed")
add_test(NAME out_of_tree.install
         COMMAND bash -c "rm -rf \"$1\" && cmake --install \"$2\" --prefix \"$1\" > \"$1.log\" 2>&1 || { cat \"$1.log\"; exit 1; }"
                 install "${GGTWIN_TEST_PREFIX}" "${CMAKE_BINARY_DIR}")
set_tests_properties(out_of_tree.install PROPERTIES FIXTURES_SETUP ggtwin_installed TIMEOUT 300)
add_test(NAME out_of_tree_plugin_builds_and_loads
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin/run_test.sh"
                 "${GGTWIN_TEST_PREFIX}" "${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin"
                 "${CMAKE_BINARY_DIR}/tests/out_of_tree")
set_tests_properties(out_of_tree_plugin_builds_and_loads PROPERTIES
                     FIXTURES_REQUIRED ggtwin_installed TIMEOUT 300)
add_test(NAME out_of_tree_gripper_is_checked_and_runs_static_household
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_gripper/run_test.sh"
                 "${GGTWIN_TEST_PREFIX}" "${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_gripper"
                 "${CMAKE_BINARY_DIR}/tests/out_of_tree_gripper")
set_tests_properties(out_of_tree_gripper_is_checked_and_runs_static_household PROPERTIES
                     FIXTURES_REQUIRED ggtwin_installed TIMEOUT 900)
# Simulation: world/objects/lift test, and robot (URDF, arm, gripper, FCL) suites, each
# against the twin's libraries it tests.
ggtwin_add_test_suite(sim_world_tests sim_world ggtwin::sim_physics)
ggtwin_add_test_suite(sim_robot_tests sim_robot ggtwin::sim_physics ggtwin::sim_collision)
ggtwin_add_test_suite(sim_camera_tests sim_camera ggtwin::sim_physics ggtwin::sim_render
                      ggtwin::sim_sensors)
# Grasp-experiment protocols: movement/kinematic-error draws, runner via the CLI.
ggtwin_add_test_suite(grasp_protocol_tests grasp_protocols ggtwin::sim_experiments)
foreach(suite sim_world_tests sim_robot_tests sim_camera_tests grasp_protocol_tests)
  if(TARGET ${suite})
    target_include_directories(${suite} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/core")
    target_compile_definitions(${suite} PRIVATE GGTWIN_TEST_PLUGIN_DIR="${GGTWIN_TEST_PLUGIN_DIR}"
                                                GGTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_libraries(${suite} PRIVATE nlohmann_json::nlohmann_json)
    add_dependencies(${suite} ggtwin ${ggtwin_plugin_targets})
  endif()
endforeach()

if(TARGET ggcnn_net)
  ggtwin_add_test_suite(ggcnn_tests ggcnn ggcnn_net)
  # The detector plugin in-process (ggcnn_detector_plugin_test.cc), on analytic views.
  target_include_directories(ggcnn_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/core")
  target_compile_definitions(ggcnn_tests PRIVATE GGTWIN_PLUGIN_OUTPUT_DIR="${GGTWIN_PLUGIN_OUTPUT_DIR}")
  add_dependencies(ggcnn_tests ggtwin_plugin_ggcnn)
  ggtwin_add_test_suite(ggcnn_io_tests ggcnn_io ggcnn_net)
  ggtwin_add_test_suite(ggcnn_detect_tests ggcnn_detect ggtwin::core ggtwin::sim
                        nlohmann_json::nlohmann_json)
  target_include_directories(ggcnn_detect_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/core")
  target_compile_definitions(ggcnn_detect_tests PRIVATE GGTWIN_TEST_PLUGIN_DIR="${GGTWIN_TEST_PLUGIN_DIR}")
  add_dependencies(ggcnn_detect_tests ggtwin ${ggtwin_plugin_targets})
endif()

# Grasp datasets (readers, targets, augmentation, rectangle metric) and GG-CNN training.
ggtwin_add_test_suite(grasp_dataset_tests grasp_dataset ggtwin::core)
if(TARGET grasp_dataset_tests)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
  target_include_directories(grasp_dataset_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/core")
  target_include_directories(grasp_dataset_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(grasp_dataset_tests PRIVATE opencv_core opencv_imgcodecs)
  target_link_libraries(grasp_dataset_tests PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(grasp_dataset_tests PRIVATE GGTWIN_TEST_PLUGIN_DIR="${GGTWIN_TEST_PLUGIN_DIR}")
  add_dependencies(grasp_dataset_tests ggtwin)
endif()
if(TARGET ggcnn_train)
  find_package(Torch REQUIRED)  # its imported targets are directory-scoped
  ggtwin_add_test_suite(ggcnn_train_tests ggcnn_train ggcnn_train)
endif()

# Real-hardware plugins: SDK plugins against fake vendor libraries, ROS1 bridge
# plugins against a real rosmaster and stand-in nodes.
add_subdirectory(hardware_sdk)
if(TARGET ggtwin_ros_common)
  add_subdirectory(hardware_ros)
endif()
if(TARGET ggtwin_plugin_robotiq_2f85)  # a Robotiq 2F-85 stand-in on a pty; needs libmodbus
  add_subdirectory(robotiq_2f85)
endif()

# Dataset generation (`ggtwin datagen`): small datasets with real physics and rendering.
ggtwin_add_test_suite(datagen_tests datagen ggtwin::sim_datagen)
if(TARGET datagen_tests)
  target_include_directories(datagen_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/core")
  target_compile_definitions(datagen_tests PRIVATE GGTWIN_TEST_PLUGIN_DIR="${GGTWIN_TEST_PLUGIN_DIR}"
                                                   GGTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(datagen_tests PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(datagen_tests ggtwin)
endif()

# docs/parameters.md is generated from the plugins' own reads and must match them.
add_test(NAME PluginParamsDocsMatchCode
         COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/parameter-docs.sh" --check
                 "$<TARGET_FILE:ggtwin>")
set_tests_properties(PluginParamsDocsMatchCode PROPERTIES SKIP_RETURN_CODE 77
                     ENVIRONMENT "GGTWIN_PLUGIN_PATH=")

# Every parser's fuzz corpus replayed through its harness (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)
