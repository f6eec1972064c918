// Folders of depth frames with an object mask, for scoring a detector on real sensor
// data (`ggtwin eval --dataset masks:DIR`). DIR holds one folder per frame:
//   depth_m.npy      float32 metres, H x W (NaN or <= 0: invalid)
//   mask.png         8-bit, H x W, non-zero = the object (or objects) a grasp should land on
//   intrinsics.json  fx, fy, cx, cy, width, height (load_intrinsics_json)
// A frame's group is its folder name before the first '_' (bin_03 -> bin).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ggtwin/camera_intrinsics.h"
#include "ggtwin/depth_image.h"

namespace ggtwin::dataset {

// A binary image, row-major, 1 = set.
struct BinaryMask {
  int width = 0, height = 0;
  std::vector<std::uint8_t> bits;

  BinaryMask() = default;
  BinaryMask(int w, int h) : width(w), height(h), bits(static_cast<std::size_t>(w) * h, 0) {}
  [[nodiscard]] bool inside(int row, int col) const {
    return row >= 0 && col >= 0 && row < height && col < width;
  }
  [[nodiscard]] bool at(int row, int col) const {
    return inside(row, col) && bits[static_cast<std::size_t>(row) * width + col] != 0;
  }
  void set(int row, int col, bool on = true) {
    bits[static_cast<std::size_t>(row) * width + col] = on ? 1 : 0;
  }
  [[nodiscard]] std::size_t count() const;
};

struct MaskFrame {
  std::string name;   // the folder's name
  std::string group;  // name before the first '_' (the whole name without one)
  DepthImage depth;
  CameraIntrinsics intrinsics;
  BinaryMask mask;
};

// The frame folders of `dir`, sorted by name (folders without depth_m.npy are not frames:
// e.g. LICENSES). InputError when `dir` is no folder or holds no frame.
std::vector<std::filesystem::path> list_mask_frames(const std::filesystem::path& dir);

// Reads one frame folder. InputError naming the frame for a missing file, a mask or
// intrinsics of another size than the depth, an empty mask or a depth with no valid pixel.
MaskFrame read_mask_frame(const std::filesystem::path& frame_dir);

// The group of a frame named `name`.
std::string mask_frame_group(const std::string& name);

}  // namespace ggtwin::dataset
