// One random scene of a generated dataset: the objects (from manifests and procedural
// shapes), their settled poses after a box drop, and the camera pose. The scene is
// what the depth frame shows and what every grasp trial of the image starts from.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "ggtwin/sim/bullet_world.h"
#include "ggtwin/sim/datagen/datagen_random.h"
#include "ggtwin/sim/object_spec.h"

namespace ggtwin::sim::datagen {

// singulated: one object; clutter: 3-8; mixed: singulated with singulated_probability;
// bare: an empty table (no graspable pixel: a check that negatives stay negative).
enum class SceneKind { mixed, singulated, clutter, bare };
SceneKind parse_scene_kind(const std::string& name);  // InputError for an unknown name
std::string scene_kind_name(SceneKind kind);

// Near things real cameras see besides the objects: static boxes placed after the drop,
// clear of every object, and views that put an object at the image border. Each kind
// with its probability per scene; sizes in metres.
struct DistractorOptions {
  bool enabled = true;
  // A bin or tote: four walls around the objects, margin_m off their bounding box.
  double bin_probability = 0.25;
  double bin_margin_min_m = 0.01, bin_margin_max_m = 0.06;
  double bin_wall_height_min_m = 0.04, bin_wall_height_max_m = 0.15;
  double bin_wall_thickness_min_m = 0.008, bin_wall_thickness_max_m = 0.02;
  // A step or shelf edge: a slab beside the objects on one side, reaching out of view.
  double step_probability = 0.25;
  double step_height_min_m = 0.01, step_height_max_m = 0.08;
  double step_gap_min_m = 0.01, step_gap_max_m = 0.08;
  // A fixture (a post, a clamp block) off to one side, often at the image border.
  double fixture_probability = 0.2;
  double fixture_side_min_m = 0.03, fixture_side_max_m = 0.08;
  double fixture_height_min_m = 0.05, fixture_height_max_m = 0.2;
  double fixture_distance_min_m = 0.1, fixture_distance_max_m = 0.25;
  // The camera aims this far off the object, so that it lies near the border of the crop.
  double border_probability = 0.2;
  double border_offset_min_m = 0.05, border_offset_max_m = 0.12;
};

struct SceneOptions {
  SceneKind kind = SceneKind::mixed;
  std::vector<ObjectSpec> manifest_objects;  // drawn uniformly (empty: procedural only)
  bool procedural = true;                    // random shapes (procedural_objects.h)
  double procedural_fraction = 0.7;          // of the objects, when both kinds are on
  double singulated_probability = 0.4;
  int clutter_min = 3, clutter_max = 8;
  // Camera: optical centre this high above the table, its axis tilted up to max_tilt
  // from the vertical through an aim point near an object, rolled at random about it.
  // The Mico's wrist camera looks 14 deg off the vertical when the tool points straight
  // down (both controllers keep it so): a model trained on views within 8 deg put its
  // grasps on the table in the twin, reading the tilted table's depth ramp as relief.
  double camera_height_min_m = 0.27, camera_height_max_m = 0.50;
  double camera_max_tilt_rad = 20.0 * M_PI / 180.0;
  double aim_jitter_m = 0.02;
  // A fixed camera over a table or bin instead, with this probability: higher views.
  double fixed_camera_probability = 0.4;
  double fixed_camera_height_min_m = 0.3, fixed_camera_height_max_m = 0.9;
  double fixed_camera_max_tilt_rad = 40.0 * M_PI / 180.0;  // real fixed cameras look obliquely
  DistractorOptions distractors;
};

struct Scene {
  std::vector<ObjectSpec> objects;                // in the order they were dropped
  std::vector<Eigen::Isometry3d> T_base_objects;  // settled poses, same order
  // Static distractors (mass 0: bin walls, steps, fixtures), in every world of the scene.
  std::vector<ObjectSpec> fixtures;
  std::vector<Eigen::Isometry3d> T_base_fixtures;
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
  SceneKind kind = SceneKind::bare;  // singulated, clutter or bare
};

// Draws the objects, drops them in a fresh BulletWorld (config `world`) and picks the
// camera, all from `rng`. Objects that left the table while settling are dropped from
// the scene.
Scene make_scene(const SceneOptions& options, const BulletWorldConfig& world, Rng& rng);

// A fresh world (config `world`) holding the scene's objects at their settled poses;
// with max_distance_m > 0 only those whose origin lies within that horizontal distance
// of near_xy_m (a grasp trial needs its neighbourhood only).
std::unique_ptr<BulletWorld> build_scene_world(const Scene& scene, const BulletWorldConfig& world,
                                               const Eigen::Vector2d& near_xy_m = {0, 0},
                                               double max_distance_m = 0.0);

}  // namespace ggtwin::sim::datagen
