// The move back to an attempt's start pose that twin clutter runs and real runs share:
// a proportional twist on position and yaw, done within 3 mm and 0.02 rad.
#pragma once

#include <Eigen/Geometry>

#include "ggtwin/twist.h"

namespace ggtwin::sim {

struct StartReturnStep {
  Twist twist;
  bool arrived = false;
  double distance_m = 0.0;
};

// `max_linear_mps` <= 0: no cap of its own (the safety limits apply on hardware).
StartReturnStep start_return_step(const Eigen::Isometry3d& T_base_tool,
                                  const Eigen::Isometry3d& T_start, double gain_per_s,
                                  double max_linear_mps, double max_yaw_radps);

}  // namespace ggtwin::sim
