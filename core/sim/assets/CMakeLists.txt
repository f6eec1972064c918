# ggtwin::sim_assets: meshes (mesh_io, HACD decomposition), object specs and manifests,
# and the objects' Bullet shapes.
ggtwin_sim_library(assets)
target_link_libraries(ggtwin_sim_assets PUBLIC ggtwin::core ggtwin::sim_base)
# Convex decomposition of user meshes (mesh_hacd.cc, `decomposition: hacd`): Bullet's
# HACD from Debian's libbullet-extras-dev; its headers come with BULLET_INCLUDE_DIRS.
find_library(GGTWIN_HACD_LIBRARY HACD REQUIRED)
target_link_libraries(ggtwin_sim_assets PRIVATE ${GGTWIN_HACD_LIBRARY})
# Object sets (objects/*.yaml): found in the source tree from a build, else installed.
target_compile_definitions(ggtwin_sim_assets PRIVATE
  GGTWIN_SOURCE_OBJECTS_DIR="${PROJECT_SOURCE_DIR}/objects"
  GGTWIN_INSTALL_OBJECTS_DIR="${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/ggtwin/objects")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/objects/" DESTINATION "${CMAKE_INSTALL_DATADIR}/ggtwin/objects")
