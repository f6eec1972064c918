// Reading depth images from files: float32 TIFF in metres (LZW too, as Jacquard ships),
// 16-bit PNG in depth units (millimetres by default), or .npy float32 metres (H x W or
// H x W x 1). Zero and negative depths become NaN (invalid).
#pragma once

#include <filesystem>

#include "ggtwin/depth_image.h"

namespace ggtwin {

struct DepthReadOptions {
  double png_depth_scale_m = 0.001;  // metres per PNG unit
};

// Throws InputError naming the file: unreadable, unsupported type, wrong shape, empty.
DepthImage read_depth_image(const std::filesystem::path& path,
                            const DepthReadOptions& options = {});

}  // namespace ggtwin
