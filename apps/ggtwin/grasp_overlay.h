// A picture of a detection: the depth image with the top grasps drawn as rectangles
// (jaws across the grasp axis), and the Q map beside it at the same height.
#pragma once

#include <filesystem>
#include <string>

#include "ggtwin/dataset/mask_frames.h"
#include "ggtwin/depth_image.h"
#include "ggtwin/grasp_detector.h"

namespace ggtwin::cli {

// With `mask`, the object's outline is drawn in green and `caption` written on top.
void write_grasp_overlay(const std::filesystem::path& png, const DepthImage& depth,
                         const Detection& detection, const dataset::BinaryMask* mask = nullptr,
                         const std::string& caption = "depth + top grasps");

// The depth image alone with one grasp drawn and a caption (report pages).
void write_depth_with_grasp(const std::filesystem::path& png, const DepthImage& depth,
                            const ImageGrasp* grasp, const std::string& caption);

}  // namespace ggtwin::cli
