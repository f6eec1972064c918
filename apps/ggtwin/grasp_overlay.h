// A picture of a detection: the depth image with the top grasps drawn as rectangles
// (jaws across the grasp axis), and the Q map beside it at the same height.
#pragma once

#include <filesystem>

#include "ggtwin/depth_image.h"
#include "ggtwin/grasp_detector.h"

namespace ggtwin::cli {

void write_grasp_overlay(const std::filesystem::path& png, const DepthImage& depth,
                         const Detection& detection);

}  // namespace ggtwin::cli
