# Stand-in devices for testing real-hardware drivers without the hardware, installed as
# ggtwin::hw_standin (static): a Modbus RTU register map served on a pseudo-terminal
# through libmodbus. Built where libmodbus is (core/hw/CMakeLists.txt).
add_library(ggtwin_hw_standin STATIC src/modbus_rtu_standin.cc)
add_library(ggtwin::hw_standin ALIAS ggtwin_hw_standin)
target_include_directories(ggtwin_hw_standin PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ggtwin_hw_standin PUBLIC ggtwin::hw_common PkgConfig::GGTWIN_LIBMODBUS)
set_target_properties(ggtwin_hw_standin PROPERTIES EXPORT_NAME hw_standin)
ggtwin_target_warnings(ggtwin_hw_standin)
install(TARGETS ggtwin_hw_standin EXPORT ggtwinTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ggtwin DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
