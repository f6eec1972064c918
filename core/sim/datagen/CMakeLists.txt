# ggtwin::sim_datagen: dataset generation (`ggtwin datagen`, src/DATAGEN.md): scenes,
# candidate grasps, floating-gripper trials, images and their export.
ggtwin_sim_library(datagen)
target_link_libraries(ggtwin_sim_datagen
  PUBLIC ggtwin::core ggtwin::sim_assets ggtwin::sim_robot ggtwin::sim_physics
         ggtwin::sim_collision ggtwin::sim_render ggtwin::sim_sensors
  PRIVATE ggtwin::sim_base nlohmann_json::nlohmann_json Threads::Threads)
