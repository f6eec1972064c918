# A plugin built outside the ggtwin tree, against an installed ggtwin only.
cmake_minimum_required(VERSION 3.25)
project(ggtwin_out_of_tree_example LANGUAGES CXX)
find_package(ggtwin 0.1 REQUIRED)
ggtwin_add_plugin(out_of_tree_gripper SOURCES parallel_jaw_gripper.cc)
