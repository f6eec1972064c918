ggtwin_add_plugin(file_camera SOURCES file_camera.cc)
