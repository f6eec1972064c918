// Shared helpers of the sim_camera tests: scenes with known geometry, camera poses, and
// EGL availability (tests that need EGL skip with the reason when no display opens).
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "ggtwin/error.h"
#include "ggtwin/sim/bullet_world.h"
#include "ggtwin/sim/render_depth.h"
#include "ggtwin/transforms.h"
#include "support/skip_in_ci.h"

namespace ggtwin::sim::test {

// Optical frame at `position`, z along `forward`, x along `right` (made orthogonal).
inline Eigen::Isometry3d camera_pose(const Eigen::Vector3d& position,
                                     const Eigen::Vector3d& forward,
                                     const Eigen::Vector3d& right_hint) {
  return optical_frame_looking_along(position, forward, right_hint);
}

// Straight down from `height_m` above the workspace centre.
inline Eigen::Isometry3d looking_down(double height_m, double x = 0.45, double y = 0.0) {
  return camera_pose({x, y, height_m}, {0, 0, -1}, {0, -1, 0});
}

inline ObjectSpec box_spec(const Eigen::Vector3d& size_m, double no_return_fraction = 0.0) {
  ObjectSpec s;
  s.name = "test_box";
  s.set = "test";
  s.no_return_fraction = no_return_fraction;
  ShapePart part;
  part.kind = ShapePart::Kind::box;
  part.size_m = size_m;
  s.parts.push_back(part);
  return s;
}

inline Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// The renderer, or the reason it cannot start (EGL: no display here).
inline std::unique_ptr<DepthRenderer> try_renderer(const std::string& backend, std::string* why) {
  DepthRendererOptions o;
  o.backend = backend;
  try {
    return make_depth_renderer(o);
  } catch (const InputError& e) {
    *why = e.what();
    return nullptr;
  }
}

}  // namespace ggtwin::sim::test

// Skips the test, saying why, when the EGL backend cannot open a display.
#define GGTWIN_RENDERER_OR_SKIP(var, backend)                                                     \
  std::string var##_why;                                                                          \
  auto var = ::ggtwin::sim::test::try_renderer(backend, &var##_why);                              \
  if (!var) {                                                                                     \
    if (std::string(backend) == "egl") GGTWIN_SKIP_MISSING_TOOL("no EGL display: " << var##_why); \
    FAIL() << var##_why;                                                                          \
  }
