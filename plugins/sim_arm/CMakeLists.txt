ggtwin_add_plugin(sim_arm SOURCES sim_arm.cc LIBRARIES ggtwin::sim)
# The default robot: the repository's URDF from a build, else the installed copy.
target_compile_definitions(ggtwin_plugin_sim_arm PRIVATE
  GGTWIN_SOURCE_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
  GGTWIN_INSTALL_ROBOTS_DIR="${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/ggtwin/robots")
# The robot descriptions: the arm, the arm with its KG-2, and each shipped hand with its
# gripper spec (the generators stay in the repository).
install(DIRECTORY "${PROJECT_SOURCE_DIR}/robots/" DESTINATION "${CMAKE_INSTALL_DATADIR}/ggtwin/robots"
        FILES_MATCHING PATTERN "*.urdf" PATTERN "*.yaml")
