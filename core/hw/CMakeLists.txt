# Support libraries of the real-hardware plugins (none is a plugin): vendor library
# loading, the watchdog command thread and a pty (common), stand-in devices for driver
# tests (standin, with libmodbus), the one Kinova USB session the arm and gripper
# plugins share (kinova_usb), and joining the ROS graph (ros).
add_subdirectory(common)
# Modbus RTU through libmodbus (Debian's libmodbus-dev; scripts/setup-debian.sh installs
# it). Where it is missing the stand-in library, the robotiq_2f85 plugin and its tests
# are skipped, so the rest still builds.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(GGTWIN_LIBMODBUS QUIET IMPORTED_TARGET GLOBAL libmodbus)
endif()
if(GGTWIN_LIBMODBUS_FOUND)
  add_subdirectory(standin)
else()
  message(STATUS "ggtwin: libmodbus not found; ggtwin::hw_standin and robotiq_2f85 skipped")
endif()
add_subdirectory(kinova_usb)
add_subdirectory(ros)
