ggtwin_add_plugin(sim_camera SOURCES sim_camera.cc LIBRARIES ggtwin::sim)
