# Installs the CMake package so out-of-tree plugins can find_package(ggtwin) and use
# ggtwin_add_plugin() exactly as in-tree ones do.
include(CMakePackageConfigHelpers)
if(TARGET ggtwin_hw_standin)
  set(GGTWIN_HAS_HW_STANDIN ON)
else()
  set(GGTWIN_HAS_HW_STANDIN OFF)
endif()
set(GGTWIN_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/ggtwin")
install(EXPORT ggtwinTargets NAMESPACE ggtwin:: DESTINATION "${GGTWIN_CMAKE_DIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/ggtwinConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/ggtwinConfig.cmake" INSTALL_DESTINATION "${GGTWIN_CMAKE_DIR}"
  PATH_VARS CMAKE_INSTALL_LIBDIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/ggtwinConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/ggtwinConfig.cmake" "${PROJECT_BINARY_DIR}/ggtwinConfigVersion.cmake"
        DESTINATION "${GGTWIN_CMAKE_DIR}")
