#include "ggtwin/sim/datagen/procedural_objects.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ggtwin::sim::datagen {
namespace {

ShapePart box_part(const Eigen::Vector3d& size_m) {
  ShapePart p;
  p.kind = ShapePart::Kind::box;
  p.size_m = size_m;
  return p;
}

// A box whose smallest side is graspable: sides 15-60 mm, one up to 110 mm (long bars).
void make_box(Rng& rng, ObjectSpec& o, double& volume_m3) {
  Eigen::Vector3d s(rng.uniform(0.015, 0.06), rng.uniform(0.015, 0.06), rng.uniform(0.015, 0.05));
  if (rng.chance(0.3)) s.x() = rng.uniform(0.06, 0.11);
  o.parts.push_back(box_part(s));
  volume_m3 = s.prod();
}

void make_cylinder(Rng& rng, ObjectSpec& o, double& volume_m3, bool capsule) {
  ShapePart p;
  p.kind = capsule ? ShapePart::Kind::capsule : ShapePart::Kind::cylinder;
  p.radius_m = rng.uniform(0.008, capsule ? 0.025 : 0.032);
  p.height_m = rng.uniform(capsule ? 0.01 : 0.02, capsule ? 0.08 : 0.11);
  o.parts.push_back(p);
  volume_m3 = M_PI * p.radius_m * p.radius_m * p.height_m +
              (capsule ? 4.0 / 3.0 * M_PI * std::pow(p.radius_m, 3) : 0.0);
}

// The hull of 8-16 points on a random ellipsoid (radii 8-32 mm), jittered inwards.
void make_blob(Rng& rng, ObjectSpec& o, double& volume_m3) {
  const Eigen::Vector3d radii(rng.uniform(0.008, 0.032), rng.uniform(0.008, 0.032),
                              rng.uniform(0.008, 0.03));
  ShapePart p;
  p.kind = ShapePart::Kind::hull;
  const int n = rng.uniform_int(8, 16);
  for (int i = 0; i < n; ++i) {
    const double z = rng.uniform(-1.0, 1.0), phi = rng.uniform(0.0, 2.0 * M_PI);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z)), k = rng.uniform(0.75, 1.0);
    p.points_m.emplace_back(k * radii.x() * r * std::cos(phi), k * radii.y() * r * std::sin(phi),
                            k * radii.z() * z);
  }
  o.parts.push_back(p);
  volume_m3 = 0.5 * 4.0 / 3.0 * M_PI * radii.prod();  // about half the ellipsoid
}

// Two boxes joined in an L (an object with a concave corner).
void make_l_shape(Rng& rng, ObjectSpec& o, double& volume_m3) {
  const double t = rng.uniform(0.012, 0.03), h = rng.uniform(0.015, 0.04);
  const double a = rng.uniform(0.04, 0.09), b = rng.uniform(0.03, 0.07);
  ShapePart p1 = box_part({a, t, h});
  ShapePart p2 = box_part({t, b, h});
  p2.T_object_part.translation() = Eigen::Vector3d(0.5 * (a - t), 0.5 * (b + t), 0.0);
  o.parts.push_back(p1);
  o.parts.push_back(p2);
  volume_m3 = (a * t + t * b) * h;
}

}  // namespace

ObjectSpec random_procedural_object(Rng& rng, int index) {
  ObjectSpec o;
  o.set = "procedural";
  double volume_m3 = 0.0;
  const double kind = rng.uniform01();
  std::string name;
  if (kind < 0.3) {
    make_box(rng, o, volume_m3);
    name = "box";
  } else if (kind < 0.5) {
    make_cylinder(rng, o, volume_m3, false);
    name = "cylinder";
  } else if (kind < 0.65) {
    make_cylinder(rng, o, volume_m3, true);
    name = "capsule";
  } else if (kind < 0.88) {
    make_blob(rng, o, volume_m3);
    name = "blob";
  } else {
    make_l_shape(rng, o, volume_m3);
    name = "l_shape";
  }
  o.name = "procedural_" + name + "_" + std::to_string(index);
  const double density_kgpm3 = rng.uniform(150.0, 900.0);
  o.mass_kg = std::clamp(density_kgpm3 * volume_m3, 0.02, 0.4);
  o.friction = rng.uniform(0.5, 1.0);
  o.source = "procedural";
  return o;
}

}  // namespace ggtwin::sim::datagen
