// Object manifests (objects/<set>.yaml): a set name and a list of objects, each with
// its physical properties and a shape made of parts. Errors are ConfigError
// "file:line:column: message (at objects[i].key)"; a mesh that does not exist is
// refused while reading, naming the manifest element.
//
//   set: household
//   objects:
//     - name: mug                 # lower_snake_case, unique in the set
//       mass_kg: 0.25             # required
//       friction: 0.8             # optional: friction, rolling_friction_m,
//       scale: 1.0                #   spinning_friction_m, restitution, scale
//       no_depth_return: 0.5      # black/reflective: true (no pixel returns depth),
//                                 #   false (default) or the fraction that returns none
//       parts:                    # each part: one shape key, optional xyz_m / rpy_rad,
//                                 #   optional no_depth_return (overrides the object's)
//         - cylinder: {radius_m: 0.04, height_m: 0.1}
//           xyz_m: [0, 0, 0.05]
//         - ring: {inner_radius_m: 0.02, outer_radius_m: 0.03, height_m: 0.01,
//                  arc_rad: 3.14, segments: 6}
//
// Shape keys: box {size_m: [x,y,z]}, sphere {radius_m}, cylinder {radius_m, height_m}
// (axis z), capsule {radius_m, height_m} (cylinder part, axis z), hull {points_m:
// [[x,y,z], ...]}, ellipsoid {radii_m: [a,b,c]} (a generated hull), ring
// {inner_radius_m, outer_radius_m, height_m, arc_rad (2 pi), segments (12)} (annulus
// sectors about z, from +x), chain {points_m: [[x,y,z], ...], radius_m} (capsules
// along a polyline: cables), mesh {file, decomposition: hull|given|hacd, max_hulls
// (16), concavity_m (0.01)} (OBJ/STL; ${VAR} expands, relative paths from the
// manifest's folder; max_hulls and concavity_m only with hacd, see mesh_hacd.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ggtwin/params.h"
#include "ggtwin/sim/object_spec.h"

namespace ggtwin::sim {

struct ObjectManifest {
  std::string set;
  std::filesystem::path file;
  std::vector<ObjectSpec> objects;
  // The object called `name`, or an InputError listing the names the set has.
  [[nodiscard]] const ObjectSpec& get(const std::string& name) const;
};

ObjectManifest load_object_manifest(const std::filesystem::path& file);
// The same from YAML text; `label` names the text in errors, `base_dir` resolves paths.
ObjectManifest parse_object_manifest(const std::string& yaml_text, const std::string& label,
                                     const std::filesystem::path& base_dir);
// One object entry (a map) of a manifest or of a scenario's parameters.
ObjectSpec parse_object_spec(const Params& entry, const std::string& set);

// The folder of the project's own object sets: $GGTWIN_OBJECTS_DIR, else the source
// tree's objects/ (build tree), else <prefix>/share/ggtwin/objects.
std::filesystem::path default_objects_dir();

}  // namespace ggtwin::sim
