// Converts a ggtwin dataset (ggtwin/dataset/ggtwin_format.h) to Jacquard-format files, so
// that the Python GG-CNN / GR-ConvNet loaders can train on it. For image i (stem
// "ggtwin_NNNNNN"): OUT/<stem>/0_<stem>_perfect_depth.tiff (float32 metres, one channel,
// 0 where the depth is invalid, as Jacquard's loaders expect) and
// OUT/<stem>/0_<stem>_grasps.txt with one line per positive grasp,
// "x;y;angle_deg;opening;jaw_size": x = column, y = row, sizes in pixels, and the angle in
// Jacquard's sense, clockwise as seen in the image, i.e. the negated ImageGrasp angle
// (the Python loader negates it back).
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

#include "ggtwin/depth_image.h"

namespace ggtwin::sim::datagen {

struct JacquardExport {
  std::size_t images = 0;
  std::size_t positives = 0;
};

// Every complete image of `from_dir` into `out_dir` (created); files written atomically.
JacquardExport export_jacquard(const std::filesystem::path& from_dir,
                               const std::filesystem::path& out_dir);

// An uncompressed single-strip little-endian float32 TIFF of `depth` (NaN kept).
void write_float_tiff(const std::filesystem::path& path, const DepthImage& depth);

}  // namespace ggtwin::sim::datagen
