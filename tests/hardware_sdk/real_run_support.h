// Shared by the tests that run grasp experiments on the real-rig plugins with the
// stand-in vendor libraries: the stand-in camera's depth frames and the scenario.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "ggtwin/npy.h"
#include "test_paths.h"

namespace ggtwin::test {

// A table 0.45 m below the camera with a 4 cm x 10 cm block 8 cm tall in the middle.
inline std::filesystem::path write_block_frames(const std::string& name) {
  const auto dir = scratch_dir(name);
  std::vector<float> d(640 * 480, 0.45f);
  for (int r = 190; r < 290; ++r)
    for (int c = 300; c < 340; ++c) d[static_cast<std::size_t>(r * 640 + c)] = 0.37f;
  write_npy(dir / "frame_0.npy", {480, 640}, d.data());
  return dir;
}

// The static protocol on the household set's mug, `trials` times, on the SDK plugins.
inline std::filesystem::path write_real_scenario(const std::filesystem::path& dir, int trials = 2) {
  const auto file = dir / "real_static.yaml";
  std::ofstream(file) << "name: real_static\nseed: 1\n"
                         "protocol:\n  kind: static\n  object_sets: [household]\n"
                         "  objects: [mug]\n  trials: "
                      << trials
                      << "\n  controllers: [open_loop]\n"
                         "  max_attempt_s: 40\n  lift_hold_s: 0.2\n"
                         "safety:\n  max_linear_mps: 0.3\n"
                         "camera:\n  plugin: realsense_camera\n  library: " GGTWIN_FAKE_RS2
                         "\narm:\n  plugin: kinova_arm\n  library: " GGTWIN_FAKE_KINOVA
                         "\n  armed: true\n  max_linear_mps: 0.3\n"
                         "gripper:\n  plugin: kinova_gripper\n  library: " GGTWIN_FAKE_KINOVA
                         "\ndetector: nearest_surface_detector\n"
                         "controller:\n  plugin: open_loop\n  pregrasp_height_m: 0.12\n";
  return file;
}

}  // namespace ggtwin::test
