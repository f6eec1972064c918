# ggtwin_add_plugin(NAME SOURCES ... [LIBRARIES ...])
# Builds a plugin as a MODULE library named ggtwin_plugin_<NAME>.so into the plugin
# folder of the build tree (and installs it into the plugin folder of the prefix).
function(ggtwin_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target ggtwin_plugin_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ggtwin::core ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY "${GGTWIN_PLUGIN_OUTPUT_DIR}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    INSTALL_RPATH "$ORIGIN/../..")
  ggtwin_target_warnings(${target})
  install(TARGETS ${target} LIBRARY DESTINATION "${GGTWIN_PLUGIN_SUBDIR}")
  set_property(GLOBAL APPEND PROPERTY GGTWIN_PLUGIN_TARGETS ${target})
endfunction()
