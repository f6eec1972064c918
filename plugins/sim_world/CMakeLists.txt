ggtwin_add_plugin(sim_world SOURCES sim_world.cc LIBRARIES ggtwin::sim)
