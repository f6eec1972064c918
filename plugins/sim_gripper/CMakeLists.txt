ggtwin_add_plugin(sim_gripper SOURCES sim_gripper.cc LIBRARIES ggtwin::sim)
