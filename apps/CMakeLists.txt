# The `ggtwin` command line: one executable, one file per sub-command.
file(GLOB GGTWIN_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ggtwin/*.cc")
add_executable(ggtwin ${GGTWIN_CLI_SOURCES})
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs imgproc)
target_include_directories(ggtwin SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(ggtwin PRIVATE ggtwin::core ggtwin::sim CLI11::CLI11 nlohmann_json::nlohmann_json
                             opencv_core opencv_imgcodecs opencv_imgproc)
ggtwin_target_warnings(ggtwin)
# The 3-D replay page, the pair view of `ggtwin compare --html` and the depth-frame
# drawing both use (apps/replay/), embedded so that the app needs no installed data file
# of its own.
foreach(embed "viewer.html;kReplayViewerHtml;replay_viewer_html.h"
              "pair_view.html;kPairViewHtml;pair_view_html.h"
              "depth_frames.js;kDepthFramesJs;depth_frames_js.h")
  list(GET embed 0 GGTWIN_EMBED_FILE)
  list(GET embed 1 GGTWIN_EMBED_NAME)
  list(GET embed 2 header)
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/replay/${GGTWIN_EMBED_FILE}" GGTWIN_EMBED_TEXT)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                                         "${CMAKE_CURRENT_SOURCE_DIR}/replay/${GGTWIN_EMBED_FILE}")
  configure_file(replay/embedded_text.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/${header}"
                 @ONLY)
endforeach()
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
