# The `ggtwin` command line: one executable, one file per sub-command.
file(GLOB GGTWIN_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ggtwin/*.cc")
add_executable(ggtwin ${GGTWIN_CLI_SOURCES})
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs imgproc)
target_include_directories(ggtwin SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(ggtwin PRIVATE ggtwin::core ggtwin::sim CLI11::CLI11 nlohmann_json::nlohmann_json
                             opencv_core opencv_imgcodecs opencv_imgproc)
ggtwin_target_warnings(ggtwin)
install(TARGETS ggtwin RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/ggtwin)
