ggtwin_add_plugin(kinematic_arm SOURCES kinematic_arm.cc)
