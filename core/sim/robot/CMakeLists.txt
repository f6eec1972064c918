# ggtwin::sim_robot: URDF robots (robot_model), their Bullet multibodies, Cartesian
# velocity control of the arm and the fingers' shapes.
find_package(urdfdom REQUIRED)
ggtwin_sim_library(robot)
# Link meshes are read with mesh_io (assets).
target_link_libraries(ggtwin_sim_robot PUBLIC ggtwin::core
                                       PRIVATE ggtwin::sim_base ggtwin::sim_assets
                                               urdfdom::urdfdom_model)
# URDF checks (robot_model.cc) read the XML with TinyXML, the parser urdfdom itself uses.
find_library(GGTWIN_TINYXML_LIBRARY tinyxml REQUIRED)
target_link_libraries(ggtwin_sim_robot PRIVATE ${GGTWIN_TINYXML_LIBRARY})
