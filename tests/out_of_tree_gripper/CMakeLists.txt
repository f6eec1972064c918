# A new gripper built outside the ggtwin tree, against an installed ggtwin only: its
# description (pinch/) and a twin plugin for its drive (pinch_gripper.cc).
cmake_minimum_required(VERSION 3.25)
project(pinch_gripper LANGUAGES CXX)
find_package(ggtwin 0.1 REQUIRED)
ggtwin_add_plugin(pinch_gripper SOURCES pinch_gripper.cc LIBRARIES ggtwin::sim)
