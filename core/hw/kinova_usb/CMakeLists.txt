# One Kinova USB session per process, shared by the kinova_arm and kinova_gripper plugins
# (the API allows one InitAPI and one command stream), hence a shared library.
add_library(ggtwin_kinova_usb SHARED kinova_session.cc)
target_include_directories(ggtwin_kinova_usb PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ggtwin_kinova_usb PUBLIC ggtwin::core ggtwin::hw_common)
set_target_properties(ggtwin_kinova_usb PROPERTIES INSTALL_RPATH "$ORIGIN")
ggtwin_target_warnings(ggtwin_kinova_usb)
install(TARGETS ggtwin_kinova_usb LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
