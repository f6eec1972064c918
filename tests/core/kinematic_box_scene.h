// A recorded frame and a kinematic rig for tests that drive the control loop without
// physics: a table 0.5 m below the camera with a 60 x 20 px box 50 mm proud of it,
// long along u, right below a camera that looks straight down from the tool.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ggtwin/npy.h"

namespace ggtwin::test {

inline void write_box_scene(const std::filesystem::path& file) {
  const int w = 160, h = 120;
  std::vector<float> depth(static_cast<std::size_t>(w * h), 0.5f);
  for (int r = 50; r < 70; ++r)
    for (int c = 50; c < 110; ++c) depth[static_cast<std::size_t>(r * w + c)] = 0.45f;
  write_npy(file, {h, w}, depth.data());
}

// The roles of a kinematic open-loop rig over `frames/` (beside the scenario file), the
// tool starting 0.55 m up with the camera at the tool.
inline constexpr char kKinematicBoxRoles[] =
    "world: {plugin: kinematic_world, step_s: 0.002}\n"
    "camera: {plugin: file_camera, folder: frames, fx: 200, fy: 200, cx: 79.5, cy: 59.5}\n"
    "arm: {plugin: kinematic_arm, start_xyz_m: [0, 0, 0.55], camera_xyz_m: [0, 0, 0], "
    "camera_rpy_rad: [0, 0, 0]}\n"
    "gripper: {plugin: kinematic_gripper}\n"
    "detector: nearest_surface_detector\n"
    "controller: open_loop\n";

}  // namespace ggtwin::test
