# A plugin built outside the ggtwin tree, against an installed ggtwin only, and (where
# ggtwin was built with libmodbus) a driver-style test program on its stand-in helpers.
cmake_minimum_required(VERSION 3.25)
project(ggtwin_out_of_tree_example LANGUAGES CXX)
find_package(ggtwin 0.1 REQUIRED)
ggtwin_add_plugin(out_of_tree_gripper SOURCES parallel_jaw_gripper.cc)
if(TARGET ggtwin::hw_standin)
  add_executable(standin_round_trip standin_round_trip.cc)
  target_compile_features(standin_round_trip PRIVATE cxx_std_20)
  target_link_libraries(standin_round_trip PRIVATE ggtwin::hw_standin)
endif()
