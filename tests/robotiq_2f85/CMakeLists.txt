# robotiq_2f85 against a stand-in 2F-85 that serves the gripper's register map as Modbus
# RTU on a pseudo-terminal (robotiq_standin.h), and the plugin's register codec on the
# manual's example frames. Both ends speak through libmodbus.
ggtwin_add_test_suite(robotiq_2f85_tests . ggtwin::core ggtwin::hw_standin)
target_sources(robotiq_2f85_tests PRIVATE robotiq_standin.cc
               "${PROJECT_SOURCE_DIR}/plugins/robotiq_2f85/robotiq_registers.cc")
target_include_directories(robotiq_2f85_tests PRIVATE "${PROJECT_SOURCE_DIR}/plugins/robotiq_2f85")
target_compile_definitions(robotiq_2f85_tests PRIVATE
  GGTWIN_PLUGIN_OUTPUT_DIR="${GGTWIN_PLUGIN_OUTPUT_DIR}")
add_dependencies(robotiq_2f85_tests ggtwin_plugin_robotiq_2f85)
