// What one simulated object is, as an object manifest describes it (objects/*.yaml):
// physical properties plus a collision shape made of convex parts. Read by
// load_object_manifest() (object_manifest.h), built into Bullet by build_object_shape().
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ggtwin::sim {

// One convex piece of an object's shape, in the object frame (metres, radians).
struct ShapePart {
  enum class Kind { box, sphere, cylinder, capsule, hull, mesh };
  Kind kind = Kind::box;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // box: full extents x, y, z
  double radius_m = 0.0;                             // sphere, cylinder, capsule
  double height_m = 0.0;  // cylinder: full height along z; capsule: cylinder part along z
  std::vector<Eigen::Vector3d> points_m;  // hull: the convex hull of these points
  // mesh: an OBJ or STL file. decomposition "hull" = one convex hull of all vertices;
  // "given" = each OBJ object/group ('o'/'g') is one convex part (e.g. a VHACD output);
  // "hacd" = a convex decomposition computed by HACD (mesh_hacd.h) into at most
  // max_hulls parts, with at most concavity_m (metres, after `scale`) of concavity.
  std::filesystem::path mesh_file;
  std::string decomposition = "hull";
  int max_hulls = 16;
  double concavity_m = 0.01;
  Eigen::Isometry3d T_object_part = Eigen::Isometry3d::Identity();
  // Overrides the object's no_return_fraction for this part (e.g. a black handle on a
  // metal shaft: only the handle is hard for the depth camera to see).
  std::optional<double> no_return_fraction;
};

struct ObjectSpec {
  std::string name;       // lower_snake_case, unique within its set, e.g. "golf_ball"
  std::string set;        // e.g. "household"
  double mass_kg = 0.1;   // 0: a static body (fixtures; manifests require a positive mass)
  double friction = 0.8;  // Coulomb coefficient (Bullet combines by product)
  double rolling_friction = 0.0005;  // m; stops spheres rolling forever
  // m; torsional friction about the contact normal. Flat contacts resist turning through
  // their several contact points; a sphere's single point needs this, or a ball dropped
  // with spin turns on the spot forever.
  double spinning_friction = 0.0;
  double restitution = 0.0;
  double scale = 1.0;  // uniform scale applied to every part (and mesh)
  // Black/reflective surfaces: the fraction of their pixels that return no depth (0:
  // all return, 1: none do; the manifest's no_depth_return). Parts may override.
  double no_return_fraction = 0.0;
  std::vector<ShapePart> parts;  // at least one
  std::string source;            // "file:line:column" of the manifest entry
};

}  // namespace ggtwin::sim
