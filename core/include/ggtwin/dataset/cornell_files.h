// The Cornell grasping dataset's file formats.
#pragma once

#include <filesystem>
#include <vector>

#include "ggtwin/dataset/grasp_rectangle.h"
#include "ggtwin/depth_image.h"
#include "ggtwin/depth_preprocess.h"

namespace ggtwin::dataset {

// pcdNNNNcpos.txt / cneg.txt: four "x y" lines (x = column, y = row) per rectangle, the
// first edge along the gripper opening. Rectangles with a NaN corner are skipped.
std::vector<GraspRectangle> read_cornell_rectangles(const std::filesystem::path& path);

// pcdNNNN.txt (PCD ascii): every line of 5 tokens "x y z rgb index" whose first token is
// a number sets pixel `index` (row-major) to |(x, y, z)| / 1000 m; others are NaN.
DepthImage read_cornell_point_cloud(const std::filesystem::path& path, int width_px = 640,
                                    int height_px = 480);

// The reference's view: 300 px around the mean of the positive rectangles' corners,
// shifted inside the image (centred when there are none).
CropWindow cornell_window(const DepthImage& depth, const std::vector<GraspRectangle>& positives,
                          int output_size);

}  // namespace ggtwin::dataset
