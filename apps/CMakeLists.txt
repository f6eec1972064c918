# The `ggtwin` command line: one executable, one file per sub-command.
file(GLOB GGTWIN_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ggtwin/*.cc")
add_executable(ggtwin ${GGTWIN_CLI_SOURCES})
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs imgproc)
target_include_directories(ggtwin SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(ggtwin PRIVATE ggtwin::core ggtwin::sim CLI11::CLI11 nlohmann_json::nlohmann_json
                             opencv_core opencv_imgcodecs opencv_imgproc)
ggtwin_target_warnings(ggtwin)
# The 3-D replay page (apps/replay/viewer.html), embedded so that `ggtwin report` needs
# no installed data file of its own.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/replay/viewer.html" GGTWIN_REPLAY_VIEWER_HTML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                                       "${CMAKE_CURRENT_SOURCE_DIR}/replay/viewer.html")
configure_file(replay/viewer_html.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/replay_viewer_html.h"
               @ONLY)
target_include_directories(ggtwin PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
# `ggtwin eval` runs the detector's pipeline (ggcnn_net); `ggtwin train` needs libtorch.
target_link_libraries(ggtwin PRIVATE ggcnn_net)
if(TARGET ggcnn_train)
  find_package(Torch REQUIRED)  # its imported targets are directory-scoped
  target_link_libraries(ggtwin PRIVATE ggcnn_train)
  target_compile_definitions(ggtwin PRIVATE GGTWIN_WITH_TRAINING=1)
endif()
install(TARGETS ggtwin RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/ggtwin)
# `ggtwin compare RUN paper` reads the paper's figures from paper.yaml: the source tree's
# in a build, the installed one after `cmake --install`.
target_compile_definitions(
  ggtwin PRIVATE GGTWIN_SOURCE_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios"
                 GGTWIN_INSTALL_SCENARIO_DIR="${CMAKE_INSTALL_FULL_DATADIR}/ggtwin/scenarios")
