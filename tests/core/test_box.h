// A box object for the test suites (friction 0.9, like rubber on plastic).
#pragma once

#include <Eigen/Core>

#include "ggtwin/sim/object_spec.h"

namespace ggtwin::test {

inline ggtwin::sim::ObjectSpec box(const Eigen::Vector3d& size_m, double mass_kg = 0.1) {
  ggtwin::sim::ObjectSpec o;
  o.name = "test_box";
  o.mass_kg = mass_kg;
  o.friction = 0.9;
  ggtwin::sim::ShapePart p;
  p.kind = ggtwin::sim::ShapePart::Kind::box;
  p.size_m = size_m;
  o.parts.push_back(p);
  return o;
}

}  // namespace ggtwin::test
