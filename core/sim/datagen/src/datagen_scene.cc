#include "ggtwin/sim/datagen/datagen_scene.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>

#include "ggtwin/error.h"
#include "ggtwin/sim/box_drop.h"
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

ObjectSpec static_box(const std::string& name, const Eigen::Vector3d& size_m) {
  ObjectSpec o;
  o.name = name;
  o.set = "fixture";
  o.mass_kg = 0.0;  // static in Bullet
  o.friction = 0.6;
  ShapePart p;
  p.kind = ShapePart::Kind::box;
  p.size_m = size_m;
  o.parts.push_back(p);
  return o;
}

// The objects' bounding rectangle on the table (x min, y min, x max, y max) and top height.
struct Footprint {
  Eigen::Vector2d lo{0, 0}, hi{0, 0};
};

Footprint objects_footprint(const BulletWorld& world, const std::vector<int>& ids,
                            const Eigen::Vector2d& fallback_xy) {
  Footprint f;
  f.lo = f.hi = fallback_xy;
  bool any = false;
  for (const SimObject& s : world.objects()) {
    if (std::find(ids.begin(), ids.end(), s.id) == ids.end() || s.body == nullptr) continue;
    btVector3 lo, hi;
    s.body->getCollisionShape()->getAabb(s.body->getWorldTransform(), lo, hi);
    const Eigen::Vector2d l(lo.x(), lo.y()), h(hi.x(), hi.y());
    f.lo = any ? f.lo.cwiseMin(l) : l;
    f.hi = any ? f.hi.cwiseMax(h) : h;
    any = true;
  }
  return f;
}

void add_fixture(Scene& scene, ObjectSpec spec, const Eigen::Vector3d& centre_m, double yaw_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = centre_m;
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  spec.name += "_" + std::to_string(scene.fixtures.size());
  scene.fixtures.push_back(std::move(spec));
  scene.T_base_fixtures.push_back(T);
}

// Bin walls, a step and a fixture around the settled objects (footprint `f`), each with
// its probability. Every draw is made whether or not its kind is placed, so that the
// kinds do not shift one another's draws.
void place_distractors(const DistractorOptions& o, const Footprint& f, double table_z_m,
                       Scene& scene, Rng& rng) {
  const bool bin = rng.chance(o.bin_probability);
  const double margin = rng.uniform(o.bin_margin_min_m, o.bin_margin_max_m);
  const double wall_h = rng.uniform(o.bin_wall_height_min_m, o.bin_wall_height_max_m);
  const double wall_t = rng.uniform(o.bin_wall_thickness_min_m, o.bin_wall_thickness_max_m);
  const bool step = rng.chance(o.step_probability);
  const double step_h = rng.uniform(o.step_height_min_m, o.step_height_max_m);
  const double step_gap = rng.uniform(o.step_gap_min_m, o.step_gap_max_m);
  const int step_side = rng.uniform_int(0, 3);
  const bool fixture = rng.chance(o.fixture_probability);
  const double fx_side = rng.uniform(o.fixture_side_min_m, o.fixture_side_max_m);
  const double fx_h = rng.uniform(o.fixture_height_min_m, o.fixture_height_max_m);
  const double fx_dist = rng.uniform(o.fixture_distance_min_m, o.fixture_distance_max_m);
  const double fx_dir = rng.uniform(0.0, 2.0 * M_PI), fx_yaw = rng.uniform(0.0, M_PI);
  if (!o.enabled) return;
  const Eigen::Vector2d lo = f.lo.array() - margin, hi = f.hi.array() + margin;
  const Eigen::Vector2d mid = 0.5 * (f.lo + f.hi), span = hi - lo;
  if (bin) {
    const double zc = table_z_m + 0.5 * wall_h;
    const double len_x = span.x() + 2 * wall_t;
    add_fixture(scene, static_box("bin_wall", {len_x, wall_t, wall_h}),
                {mid.x(), lo.y() - 0.5 * wall_t, zc}, 0.0);
    add_fixture(scene, static_box("bin_wall", {len_x, wall_t, wall_h}),
                {mid.x(), hi.y() + 0.5 * wall_t, zc}, 0.0);
    add_fixture(scene, static_box("bin_wall", {wall_t, span.y(), wall_h}),
                {lo.x() - 0.5 * wall_t, mid.y(), zc}, 0.0);
    add_fixture(scene, static_box("bin_wall", {wall_t, span.y(), wall_h}),
                {hi.x() + 0.5 * wall_t, mid.y(), zc}, 0.0);
  }
  if (step) {
    // A 0.4 m slab whose near edge runs `step_gap` beyond the objects (outside the bin).
    const double out = bin ? margin + wall_t + step_gap : step_gap, depth = 0.4, width = 0.6;
    const double zc = table_z_m + 0.5 * step_h;
    const bool along_x = step_side < 2;
    const double sign = step_side % 2 == 0 ? -1.0 : 1.0;
    Eigen::Vector3d c(mid.x(), mid.y(), zc);
    if (along_x)
      c.x() = (sign < 0 ? f.lo.x() - out : f.hi.x() + out) + sign * 0.5 * depth;
    else
      c.y() = (sign < 0 ? f.lo.y() - out : f.hi.y() + out) + sign * 0.5 * depth;
    add_fixture(scene,
                static_box("step", along_x ? Eigen::Vector3d(depth, width, step_h)
                                           : Eigen::Vector3d(width, depth, step_h)),
                c, 0.0);
  }
  if (fixture) {
    // Beyond the footprint's half-diagonal, so that it stands clear of every object.
    const double clear =
        0.5 * (f.hi - f.lo).norm() + (bin ? margin + wall_t : 0.0) + fx_side + fx_dist;
    const Eigen::Vector2d p = mid + clear * Eigen::Vector2d(std::cos(fx_dir), std::sin(fx_dir));
    add_fixture(scene, static_box("fixture", {fx_side, fx_side, fx_h}),
                {p.x(), p.y(), table_z_m + 0.5 * fx_h}, fx_yaw);
  }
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
  const std::vector<int> ids = drop_objects(world, drawn, drop_seed);
  const std::vector<SimObject> placed = world.objects();
  std::vector<int> kept;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    for (const SimObject& s : placed) {
      if (s.id != ids[k]) continue;
      const Eigen::Vector3d p = s.T_base_object.translation();
      if (p.z() < world_config.table_top_z_m - 0.01) break;  // fell off the table
      kept.push_back(ids[k]);
      scene.objects.push_back(drawn[k]);
      scene.T_base_objects.push_back(s.T_base_object);
    }
  }

  place_distractors(o.distractors,
                    objects_footprint(world, kept, world_config.workspace.center_xy_m),
                    world_config.table_top_z_m, scene, rng);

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
  const bool border = rng.chance(o.distractors.border_probability);
  const double border_m =
      rng.uniform(o.distractors.border_offset_min_m, o.distractors.border_offset_max_m);
  const double border_dir = rng.uniform(0.0, 2.0 * M_PI);
  if (o.distractors.enabled && border)
    aim += border_m * Eigen::Vector2d(std::cos(border_dir), std::sin(border_dir));
  const bool fixed_camera = rng.chance(o.fixed_camera_probability);
  const double wrist_height_m = rng.uniform(o.camera_height_min_m, o.camera_height_max_m);
  const double fixed_height_m =
      rng.uniform(o.fixed_camera_height_min_m, o.fixed_camera_height_max_m);
  const double height_m = fixed_camera ? fixed_height_m : wrist_height_m;
  const double tilt =
      rng.uniform(0.0, 1.0) * (fixed_camera ? o.fixed_camera_max_tilt_rad : o.camera_max_tilt_rad);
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
  for (std::size_t k = 0; k < scene.fixtures.size(); ++k)
    world->add_object(scene.fixtures[k], scene.T_base_fixtures[k]);
  return world;
}

}  // namespace ggtwin::sim::datagen
