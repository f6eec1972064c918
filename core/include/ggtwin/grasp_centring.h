// Centring a grasp on what lies between its fingers, from the depth it was found in.
// GG-CNN's centre is the best pixel of a smooth map; on a round or wide object it is
// often further off the object's middle than the fingers' clearance, and a finger lands
// on the object. Not in the paper: a geometric step after its pipeline (detector option
// `centre_on_depth`).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>

#include "ggtwin/grasp.h"

namespace ggtwin {

struct CentringOptions {
  double grasp_depth_m = 0.02;      // the controllers' tool depth below the centre's surface
  double pad_below_tool_m = 0.005;  // the pads reach this far past the tool point
  double jaw_m = 0.022;             // pad width across the closing line (KG-2 URDF)
  double max_extent_m = 0.07;       // an object wider than the opening: grasp left alone
  double max_shift_m = 0.025;       // the centre moves at most this far
  // Surface at or below this height is never object (the table plus a few millimetres,
  // where an object is lower than the pads reach and the walk would take the table in).
  double min_floor_z_m = -std::numeric_limits<double>::infinity();
};

// A pixel of the grid the grasp lives in -> its surface point in the base frame, or
// nothing (outside the grid, no depth).
using SurfaceLookup = std::function<std::optional<Eigen::Vector3d>(int col, int row)>;

struct CentredGrasp {
  ImageGrasp image;       // the grid pixel nearest the new centre along the closing line
  WorldGrasp world;       // centre moved along the closing axis; width at least the extent
  double extent_m = 0.0;  // object extent along the closing axis at the pads' height
  bool moved = false;
};

// Walks the closing line (and the two lines along the pads' edges) out from the centre
// until the surface drops below the pads' lowest point, and moves the centre, along the
// horizontal closing axis, midway between the outermost object points on either side.
// Done in the base frame, not the image: seen from the side, a ball's visible middle is
// on its near flank, but its silhouette's ends straddle its centre. `px_per_m` is the
// grid's pixels per metre at the centre's depth.
CentredGrasp centre_grasp_on_depth(const ImageGrasp& image, const WorldGrasp& world,
                                   const SurfaceLookup& surface, double px_per_m,
                                   const CentringOptions& options);

}  // namespace ggtwin
