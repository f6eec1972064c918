# librealsense2 is loaded at run time (no build dependency on the SDK).
ggtwin_add_plugin(realsense_camera SOURCES realsense_camera.cc rs2_library.cc
                  LIBRARIES ggtwin::hw_common)
