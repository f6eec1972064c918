#include "ggtwin/sim/datagen/datagen_scene.h"

#include <algorithm>
#include <cmath>

#include "ggtwin/error.h"
#include "ggtwin/sim/datagen/procedural_objects.h"
#include "ggtwin/transforms.h"

namespace ggtwin::sim::datagen {

SceneKind parse_scene_kind(const std::string& name) {
  if (name == "mixed") return SceneKind::mixed;
  if (name == "singulated") return SceneKind::singulated;
  if (name == "clutter") return SceneKind::clutter;
  if (name == "bare") return SceneKind::bare;
  throw InputError("unknown scene kind '" + name + "' (mixed, singulated, clutter or bare)");
}

std::string scene_kind_name(SceneKind kind) {
  switch (kind) {
    case SceneKind::mixed:
      return "mixed";
    case SceneKind::singulated:
      return "singulated";
    case SceneKind::clutter:
      return "clutter";
    case SceneKind::bare:
      return "bare";
  }
  return "mixed";
}

namespace {

std::vector<ObjectSpec> draw_objects(const SceneOptions& o, SceneKind kind, Rng& rng) {
  int count = 0;
  if (kind == SceneKind::singulated) count = 1;
  if (kind == SceneKind::clutter) count = rng.uniform_int(o.clutter_min, o.clutter_max);
  std::vector<ObjectSpec> out;
  for (int i = 0; i < count; ++i) {
    const bool procedural =
        o.manifest_objects.empty() || (o.procedural && rng.chance(o.procedural_fraction));
    if (procedural) {
      out.push_back(random_procedural_object(rng, i));
    } else {
      const int k = rng.uniform_int(0, static_cast<int>(o.manifest_objects.size()) - 1);
      out.push_back(o.manifest_objects[static_cast<std::size_t>(k)]);
    }
  }
  return out;
}

}  // namespace

Scene make_scene(const SceneOptions& o, const BulletWorldConfig& world_config, Rng& rng) {
  if (!o.procedural && o.manifest_objects.empty() && o.kind != SceneKind::bare)
    throw InputError("scene: no objects to draw from (no manifest objects, procedural off)");
  Scene scene;
  scene.kind = o.kind;
  if (o.kind == SceneKind::mixed)
    scene.kind = rng.chance(o.singulated_probability) ? SceneKind::singulated : SceneKind::clutter;
  const std::vector<ObjectSpec> drawn = draw_objects(o, scene.kind, rng);
  const std::uint64_t drop_seed = rng.fork();

  BulletWorld world(world_config);
  const std::vector<int> ids = world.drop_objects(drawn, drop_seed);
  const std::vector<SimObject> placed = world.objects();
  for (std::size_t k = 0; k < ids.size(); ++k) {
    for (const SimObject& s : placed) {
      if (s.id != ids[k]) continue;
      const Eigen::Vector3d p = s.T_base_object.translation();
      if (p.z() < world_config.table_top_z_m - 0.01) break;  // fell off the table
      scene.objects.push_back(drawn[k]);
      scene.T_base_objects.push_back(s.T_base_object);
    }
  }

  // Aim near one object (or the workspace centre), look down from a random height.
  const Workspace& ws = world_config.workspace;
  Eigen::Vector2d aim = ws.center_xy_m;
  if (!scene.T_base_objects.empty()) {
    const int k = rng.uniform_int(0, static_cast<int>(scene.T_base_objects.size()) - 1);
    const Eigen::Vector2d obj =
        scene.T_base_objects[static_cast<std::size_t>(k)].translation().head<2>();
    aim = scene.kind == SceneKind::clutter ? 0.5 * (obj + ws.center_xy_m) : obj;
  }
  aim += Eigen::Vector2d(rng.uniform(-1, 1), rng.uniform(-1, 1)) * o.aim_jitter_m;
  const double height_m = rng.uniform(o.camera_height_min_m, o.camera_height_max_m);
  const double tilt = rng.uniform(0.0, o.camera_max_tilt_rad);
  const double azimuth = rng.uniform(0.0, 2.0 * M_PI), roll = rng.uniform(0.0, 2.0 * M_PI);
  const Eigen::Vector3d forward(std::sin(tilt) * std::cos(azimuth),
                                std::sin(tilt) * std::sin(azimuth), -std::cos(tilt));
  const Eigen::Vector3d aim3(aim.x(), aim.y(), world_config.table_top_z_m);
  const Eigen::Vector3d position = aim3 - (height_m / std::cos(tilt)) * forward;
  const Eigen::Vector3d right(std::cos(roll), std::sin(roll), 0.0);
  // A right hint along the view axis cannot happen: the tilt stays far from 90 degrees.
  scene.T_base_camera = optical_frame_looking_along(position, forward, right);
  return scene;
}

std::unique_ptr<BulletWorld> build_scene_world(const Scene& scene,
                                               const BulletWorldConfig& world_config,
                                               const Eigen::Vector2d& near_xy_m,
                                               double max_distance_m) {
  auto world = std::make_unique<BulletWorld>(world_config);
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const Eigen::Isometry3d& T = scene.T_base_objects[k];
    if (max_distance_m > 0.0 && (T.translation().head<2>() - near_xy_m).norm() > max_distance_m)
      continue;
    world->add_object(scene.objects[k], T);
  }
  return world;
}

}  // namespace ggtwin::sim::datagen
