# Helpers for real-hardware plugins, installed as ggtwin::hw_common (static, linked into
# each plugin): run-time loading of vendor C libraries, the fixed-rate command thread
# with its watchdog, the frozen-reading check, and a pseudo-terminal for stand-in
# serial devices. Public headers: include/ggtwin/hw/.
add_library(ggtwin_hw_common STATIC src/dynamic_library.cc src/periodic_thread.cc
                                    src/pseudo_terminal.cc)
add_library(ggtwin::hw_common ALIAS ggtwin_hw_common)
target_include_directories(ggtwin_hw_common PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ggtwin_hw_common PUBLIC ggtwin::core ${CMAKE_DL_LIBS} Threads::Threads)
set_target_properties(ggtwin_hw_common PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                  VISIBILITY_INLINES_HIDDEN ON
                                                  EXPORT_NAME hw_common)
ggtwin_target_warnings(ggtwin_hw_common)
install(TARGETS ggtwin_hw_common EXPORT ggtwinTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ggtwin DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
