# Built where libmodbus is (core/hw/CMakeLists.txt finds it; its tests' stand-in gripper
# is a ggtwin::hw_standin).
if(NOT TARGET ggtwin_hw_standin)
  return()
endif()
ggtwin_add_plugin(robotiq_2f85 SOURCES robotiq_2f85.cc robotiq_registers.cc
                  LIBRARIES ggtwin::hw_common PkgConfig::GGTWIN_LIBMODBUS)
