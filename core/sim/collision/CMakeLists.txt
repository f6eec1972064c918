# ggtwin::sim_collision: FCL checks of the gripper against the world's objects and table.
find_package(fcl REQUIRED)
ggtwin_sim_library(collision)
target_link_libraries(ggtwin_sim_collision
  PUBLIC ggtwin::core ggtwin::sim_assets ggtwin::sim_robot ggtwin::sim_physics
  PRIVATE ggtwin::sim_base fcl)
