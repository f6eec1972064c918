// The randomisations that make the twin's training frames look like real cameras' and
// real scenes: each shows in the frames when on, and nothing of it when off.
#include "ggtwin/sim/datagen/sensor_randomisation.h"

#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "ggtwin/depth_statistics.h"
#include "ggtwin/error.h"
#include "ggtwin/sim/bullet_world.h"
#include "ggtwin/sim/datagen/datagen_scene.h"
#include "ggtwin/sim/object_manifest.h"
#include "test_paths.h"

namespace ggtwin::sim::datagen {
namespace {

// A table at 0.6 m with a 100 x 80 px box standing 50 mm on it.
RenderedDepth table_with_box() {
  RenderedDepth r;
  r.depth = DepthImage(640, 480, 0.6f);
  for (int v = 200; v < 280; ++v)
    for (int u = 270; u < 370; ++u) r.depth.at(v, u) = 0.55f;
  return r;
}

std::size_t invalid_count(const DepthImage& d) {
  std::size_t n = 0;
  for (const float z : d.depth_m) n += DepthImage::valid(z) ? 0 : 1;
  return n;
}

DrawnSensor plain_sensor(const std::string& cls = "sr300") {
  SensorRandomisationOptions o;
  o.classes = {cls};
  o.cutoff_probability = 0.0;
  o.registration_probability = 0.0;
  o.max_patches = 0;
  o.flying_max_fraction = 0.0;
  Rng rng(5);
  return draw_sensor(o, Sr300Options{}, 640, 480, 0.6, rng);
}

TEST(SensorRandomisation, OffDrawsNothingAndIsThePlainSr300Model) {
  SensorRandomisationOptions off;
  off.enabled = false;
  Rng a(3), b(3);
  const DrawnSensor d = draw_sensor(off, Sr300Options{}, 640, 480, 0.6, a);
  EXPECT_EQ(a.next(), b.next()) << "a disabled randomisation must not consume draws";
  EXPECT_EQ(d.class_name, "sr300");
  EXPECT_DOUBLE_EQ(d.intrinsics.fx, sr300_intrinsics(640, 480).fx);
  const RenderedDepth clean = table_with_box();
  const DepthImage with = apply_drawn_sensor(clean, d, off, 9);
  const DepthImage plain = apply_sr300_model(clean, d.intrinsics, Sr300Options{}, 9, 0);
  ASSERT_EQ(with.depth_m.size(), plain.depth_m.size());
  for (std::size_t i = 0; i < plain.depth_m.size(); ++i) {
    const float x = with.depth_m[i], y = plain.depth_m[i];
    ASSERT_TRUE((std::isnan(x) && std::isnan(y)) || x == y) << i;
  }
}

TEST(SensorRandomisation, EveryCameraClassIsDrawnWithItsIntrinsics) {
  SensorRandomisationOptions o;
  std::map<std::string, int> seen;
  int cut = 0;
  for (std::uint64_t s = 0; s < 400; ++s) {
    Rng rng(s);
    const DrawnSensor d = draw_sensor(o, Sr300Options{}, 640, 480, 0.6, rng);
    ++seen[d.class_name];
    EXPECT_DOUBLE_EQ(d.intrinsics.fx, camera_class(d.class_name).intrinsics.fx);
    EXPECT_DOUBLE_EQ(d.camera.depth_unit_m, camera_class(d.class_name).depth_unit_m);
    if (d.camera.max_range_m < camera_class(d.class_name).max_range_m) ++cut;
    if (d.class_name == "f200") {
      EXPECT_GT(d.registration_scale, 0.0);
    }
  }
  ASSERT_EQ(seen.size(), 4u);
  for (const auto& [name, n] : seen) EXPECT_GT(n, 60) << name;
  // The cut-off probability is 0.5; every drawn limit (0.63-0.96 m for the table at
  // 0.6 m) is nearer than the classes' own.
  EXPECT_GT(cut, 160);
  EXPECT_LT(cut, 240);
  // Scaled to another image size, the intrinsics scale with it.
  Rng rng(1);
  SensorRandomisationOptions d435;
  d435.classes = {"d435"};
  const DrawnSensor half = draw_sensor(d435, Sr300Options{}, 320, 240, 0.6, rng);
  EXPECT_NEAR(half.intrinsics.fx, 616.4 / 2, 1e-9);
  EXPECT_EQ(half.intrinsics.width, 320);
  EXPECT_THROW(camera_class("kinect_v9"), InputError);
}

TEST(SensorRandomisation, NoCameraIsDrawnThatCannotSeeTheTableAtTheCentre) {
  SensorRandomisationOptions o;
  std::set<std::string> near, far;
  for (std::uint64_t s = 0; s < 200; ++s) {
    Rng a(s), b(s);
    const DrawnSensor close = draw_sensor(o, Sr300Options{}, 640, 480, 0.28, a);
    near.insert(close.class_name);
    far.insert(draw_sensor(o, Sr300Options{}, 640, 480, 0.8, b).class_name);
    // A cut-off keeps the table at the centre in range.
    EXPECT_GT(close.camera.max_range_m, 0.28);
  }
  // At 0.28 m only the SR300 (0.15 m minimum range) sees a table with 12 cm to spare.
  EXPECT_EQ(near, (std::set<std::string>{"sr300"}));
  EXPECT_EQ(far.size(), 4u);
}

TEST(SensorRandomisation, RegistrationLeavesARegularLatticeOfHoleRowsAndColumns) {
  const std::vector<bool> holes = registration_holes(640, 480, 1.25);
  int hole_cols = 0, hole_rows = 0;
  for (int u = 0; u < 640; ++u) {
    bool col = true;
    for (int v = 0; v < 480 && col; ++v) col = holes[static_cast<std::size_t>(v) * 640 + u];
    hole_cols += col ? 1 : 0;
  }
  for (int v = 0; v < 480; ++v) {
    bool row = true;
    for (int u = 0; u < 640 && row; ++u) row = holes[static_cast<std::size_t>(v) * 640 + u];
    hole_rows += row ? 1 : 0;
  }
  // A grid 1.25 times coarser fills 4 of every 5 target lines.
  EXPECT_NEAR(hole_cols, 128, 2);
  EXPECT_NEAR(hole_rows, 96, 2);

  DrawnSensor d = plain_sensor();
  SensorRandomisationOptions o;
  const DepthImage without = apply_drawn_sensor(table_with_box(), d, o, 1);
  d.registration_scale = 1.3;
  const DepthImage with = apply_drawn_sensor(table_with_box(), d, o, 1);
  // About 1 - (1/1.3)^2 = 41 % of the pixels lose their sample.
  const double added = static_cast<double>(invalid_count(with) - invalid_count(without)) /
                       static_cast<double>(640 * 480);
  EXPECT_NEAR(added, 0.41, 0.04);
}

TEST(SensorRandomisation, HolePatchesAreConnectedRegionsMostlyOnObjects) {
  DrawnSensor d = plain_sensor();
  SensorRandomisationOptions o;
  o.patch_on_object_share = 1.0;
  o.patch_area_min_px = 200;
  o.patch_area_max_px = 400;
  const RenderedDepth clean = table_with_box();
  const DepthImage without = apply_drawn_sensor(clean, d, o, 1);
  d.patches = 6;
  d.artefact_seed = 77;
  const DepthImage with = apply_drawn_sensor(clean, d, o, 1);
  std::size_t new_holes = 0, near_box = 0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      if (DepthImage::valid(with.at(v, u)) || !DepthImage::valid(without.at(v, u))) continue;
      ++new_holes;
      // Patches centred on the box reach at most ~23 px (area 400, axis ratio 4) past it.
      if (v >= 200 - 25 && v < 280 + 25 && u >= 270 - 25 && u < 370 + 25) ++near_box;
    }
  }
  EXPECT_GT(new_holes, 600u);
  EXPECT_LT(new_holes, 6 * 400u + 1);
  EXPECT_EQ(near_box, new_holes);
  DepthStatistics s;
  s.add(with);
  EXPECT_GT(s.hole_patch_quantile_px(1.0), 150.0) << "patches are connected regions";
}

TEST(SensorRandomisation, FlyingPixelsReadBetweenTheSurfacesAtEdges) {
  DrawnSensor d = plain_sensor();
  d.camera.noise = false;
  SensorRandomisationOptions o;
  const RenderedDepth clean = table_with_box();
  DepthStatistics without, with;
  without.add(apply_drawn_sensor(clean, d, o, 1));
  d.flying_fraction = 1.0;
  d.artefact_seed = 3;
  const DepthImage flying = apply_drawn_sensor(clean, d, o, 1);
  with.add(flying);
  EXPECT_EQ(without.flying, 0u);
  EXPECT_GT(with.flying, 40u);
  // The box's two vertical edges invalidate two pixels a row each, 80 rows; all of them
  // now read between the two surfaces but those the projector's shadow took.
  std::size_t between = 0;
  for (int v = 200; v < 280; ++v)
    for (const int u : {269, 270, 369, 370}) {
      const float z = flying.at(v, u);
      if (DepthImage::valid(z)) {
        EXPECT_GT(z, 0.55f) << v << "," << u;
        EXPECT_LT(z, 0.6f) << v << "," << u;
        ++between;
      }
    }
  EXPECT_GT(between, 150u);
}

TEST(SensorRandomisation, RangeCutOffInvalidatesFarDepth) {
  DrawnSensor d = plain_sensor();
  SensorRandomisationOptions o;
  d.camera.max_range_m = 0.58;  // the table at 0.6 m is cut, the box at 0.55 m stays
  const DepthImage out = apply_drawn_sensor(table_with_box(), d, o, 1);
  EXPECT_FALSE(DepthImage::valid(out.at(100, 100)));
  EXPECT_TRUE(DepthImage::valid(out.at(240, 320)));
}

// Scenes: the 40 mm test box singulated, distractors forced on or off.
SceneOptions box_scene() {
  static const std::filesystem::path file = [] {
    // A folder per process: ctest runs this file's tests side by side.
    const auto dir = test::scratch_dir("distractor_manifest_" + std::to_string(getpid()));
    std::ofstream(dir / "box.yaml")
        << "set: test_box\nobjects:\n  - name: box40\n    mass_kg: 0.1\n"
           "    parts:\n      - box: {size_m: [0.04, 0.04, 0.04]}\n";
    return dir / "box.yaml";
  }();
  SceneOptions o;
  o.kind = SceneKind::singulated;
  o.procedural = false;
  o.manifest_objects = load_object_manifest(file).objects;
  DistractorOptions& d = o.distractors;
  d.bin_probability = d.step_probability = d.fixture_probability = d.border_probability = 0.0;
  return o;
}

TEST(SceneDistractors, BinWallsStepAndFixtureStandClearOfTheObjects) {
  SceneOptions o = box_scene();
  o.distractors.bin_probability = o.distractors.step_probability =
      o.distractors.fixture_probability = 1.0;
  const BulletWorldConfig config;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Rng rng(seed);
    const Scene scene = make_scene(o, config, rng);
    ASSERT_EQ(scene.objects.size(), 1u);
    ASSERT_EQ(scene.fixtures.size(), 6u);  // four walls, a step, a fixture
    std::multiset<std::string> kinds;
    for (const ObjectSpec& f : scene.fixtures) {
      kinds.insert(f.name.substr(0, f.name.rfind('_')));
      EXPECT_EQ(f.mass_kg, 0.0);
    }
    EXPECT_EQ(kinds.count("bin_wall"), 4u);
    EXPECT_EQ(kinds.count("step"), 1u);
    EXPECT_EQ(kinds.count("fixture"), 1u);
    // In the scene's world nothing overlaps the box, and the box is still where it settled.
    auto world = build_scene_world(scene, config);
    world->step();
    const std::vector<SimObject> all = world->objects();
    ASSERT_EQ(all.size(), 7u);
    btVector3 blo, bhi;
    all[0].body->getCollisionShape()->getAabb(all[0].body->getWorldTransform(), blo, bhi);
    for (std::size_t k = 1; k < all.size(); ++k) {
      btVector3 lo, hi;
      all[k].body->getCollisionShape()->getAabb(all[k].body->getWorldTransform(), lo, hi);
      const bool apart =
          lo.x() > bhi.x() || hi.x() < blo.x() || lo.y() > bhi.y() || hi.y() < blo.y();
      EXPECT_TRUE(apart) << all[k].name << " overlaps the box (seed " << seed << ")";
    }
    EXPECT_LT((all[0].T_base_object.translation() - scene.T_base_objects[0].translation()).norm(),
              1e-3);
  }
}

TEST(SceneDistractors, NoneWhenDisabled) {
  SceneOptions o = box_scene();
  o.distractors.bin_probability = o.distractors.step_probability =
      o.distractors.fixture_probability = o.distractors.border_probability = 1.0;
  o.distractors.enabled = false;
  Rng rng(1);
  const Scene scene = make_scene(o, BulletWorldConfig{}, rng);
  EXPECT_TRUE(scene.fixtures.empty());
  // The camera still aims at the box (within the 20 mm jitter, at any tilt).
  const Eigen::Vector3d axis = scene.T_base_camera.linear().col(2);
  const Eigen::Vector3d c = scene.T_base_camera.translation();
  const Eigen::Vector3d aim = c + axis * ((0.0 - c.z()) / axis.z());
  EXPECT_LT((aim.head<2>() - scene.T_base_objects[0].translation().head<2>()).norm(), 0.03);
}

TEST(SceneDistractors, BorderViewsAimOffTheObject) {
  SceneOptions o = box_scene();
  o.aim_jitter_m = 0.0;
  o.distractors.border_probability = 1.0;
  o.distractors.border_offset_min_m = o.distractors.border_offset_max_m = 0.1;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Rng rng(seed);
    const Scene scene = make_scene(o, BulletWorldConfig{}, rng);
    const Eigen::Vector3d axis = scene.T_base_camera.linear().col(2);
    const Eigen::Vector3d c = scene.T_base_camera.translation();
    const Eigen::Vector3d aim = c + axis * ((0.0 - c.z()) / axis.z());
    EXPECT_NEAR((aim.head<2>() - scene.T_base_objects[0].translation().head<2>()).norm(), 0.1,
                1e-6);
  }
}

TEST(SceneCamera, FixedCamerasLookFromHigher) {
  SceneOptions o = box_scene();
  o.fixed_camera_probability = 1.0;
  double highest = 0.0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Rng rng(seed);
    const Scene scene = make_scene(o, BulletWorldConfig{}, rng);
    const double h = scene.T_base_camera.translation().z();
    EXPECT_GE(h, 0.3 - 1e-9);
    EXPECT_LE(h, 0.9 + 1e-9);
    highest = std::max(highest, h);
  }
  EXPECT_GT(highest, 0.55);
  o.fixed_camera_probability = 0.0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Rng rng(seed);
    EXPECT_LE(make_scene(o, BulletWorldConfig{}, rng).T_base_camera.translation().z(), 0.5 + 1e-9);
  }
}

}  // namespace
}  // namespace ggtwin::sim::datagen
