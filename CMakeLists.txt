cmake_minimum_required(VERSION 3.25)
project(ggtwin VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "GG-CNN closed-loop grasping in a Bullet digital twin")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(GGTWIN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GGTWIN_WERROR "Treat warnings as errors in project code" ON)
option(GGTWIN_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang)" OFF)

# ccache, where installed, makes the many build trees of a 2-core machine cheap.
find_program(GGTWIN_CCACHE ccache)
if(GGTWIN_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER "${GGTWIN_CCACHE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${GGTWIN_CCACHE}")
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GgtwinWarnings)
include(GgtwinPlugin)

# The build tree mirrors the install tree (bin/, lib/, lib/ggtwin/plugins/) so one
# relative rule finds plugins from the executable in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(GGTWIN_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/ggtwin/plugins")
set(GGTWIN_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/${GGTWIN_PLUGIN_SUBDIR}")
# Installed binaries find libggtwin_core.so next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../..")

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(apps)

if(GGTWIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(GgtwinPackage)
