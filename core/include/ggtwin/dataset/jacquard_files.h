// The Jacquard dataset's grasp file format.
#pragma once

#include <filesystem>
#include <vector>

#include "ggtwin/dataset/grasp_rectangle.h"

namespace ggtwin::dataset {

// *_grasps.txt: one "x;y;angle_deg;opening;jaw" line per rectangle (x = column, y = row,
// Jacquard's angle negated to ours).
std::vector<GraspRectangle> read_jacquard_grasps(const std::filesystem::path& path);

}  // namespace ggtwin::dataset
