// Object manifests and meshes: clear errors (file, line, element) for bad input, and
// the shared user meshes (skipped where the shared data folder is absent).
#include <gtest/gtest.h>

#include <fstream>

#include "ggtwin/error.h"
#include "ggtwin/shared_data.h"
#include "ggtwin/sim/box_drop.h"
#include "ggtwin/sim/bullet_world.h"
#include "ggtwin/sim/mesh_io.h"
#include "ggtwin/sim/object_manifest.h"
#include "support/skip_in_ci.h"
#include "test_paths.h"

namespace ggtwin::sim {
namespace {

std::string error_of(const std::string& yaml, const std::filesystem::path& base = {}) {
  try {
    (void)parse_object_manifest(yaml, "bad.yaml", base);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const char* kHead = "set: test\nobjects:\n  - name: cube\n    mass_kg: 0.1\n";

TEST(ManifestErrors, UnknownKeyNamesFileLineAndElement) {
  const std::string e = error_of(std::string(kHead) + "    colour: red\n" +
                                 "    parts:\n      - box: {size_m: [0.01, 0.01, 0.01]}\n");
  EXPECT_NE(e.find("bad.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'colour'"), std::string::npos) << e;
}

TEST(ManifestErrors, MalformedNumberNamesTheElement) {
  const std::string e = error_of(
      "set: test\nobjects:\n  - name: cube\n    mass_kg: 0.1kg\n"
      "    parts:\n      - box: {size_m: [0.01, 0.01, 0.01]}\n");
  EXPECT_NE(e.find("bad.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("0.1kg"), std::string::npos) << e;
  EXPECT_NE(e.find("mass_kg"), std::string::npos) << e;
  const std::string e2 =
      error_of(std::string(kHead) + "    parts:\n      - box: {size_m: [0.01, x, 0.01]}\n");
  EXPECT_NE(e2.find("bad.yaml:6:"), std::string::npos) << e2;
}

TEST(ManifestErrors, MissingMeshNamesTheFileAndElement) {
  const std::string e =
      error_of(std::string(kHead) + "    parts:\n      - mesh: {file: no_such_mesh.obj}\n", "/tmp");
  EXPECT_NE(e.find("bad.yaml:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("mesh file not found: /tmp/no_such_mesh.obj"), std::string::npos) << e;
  EXPECT_NE(e.find("objects"), std::string::npos) << e;
}

TEST(ManifestErrors, OtherMistakesAreRefused) {
  EXPECT_NE(error_of(std::string(kHead) + "    parts: []\n").find("non-empty"), std::string::npos);
  EXPECT_NE(error_of("set: t\nobjects:\n  - name: Cube\n    mass_kg: 1\n    parts:\n"
                     "      - sphere: {radius_m: 0.01}\n")
                .find("lower_snake_case"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kHead) + "    parts:\n      - cone: {radius_m: 0.01}\n")
                .find("one shape key"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kHead) + "    parts:\n      - sphere: {radius_m: -1}\n")
                .find("positive"),
            std::string::npos);
}

TEST(Manifest, APartMayOverrideItsObjectsNoDepthReturn) {
  const ObjectManifest m = parse_object_manifest(
      "set: test\nobjects:\n  - name: screwdriver\n    mass_kg: 0.1\n"
      "    no_depth_return: true\n    parts:\n"
      "      - cylinder: {radius_m: 0.01, height_m: 0.09}\n"
      "      - ring: {inner_radius_m: 0.01, outer_radius_m: 0.02, height_m: 0.01, segments: 4}\n"
      "        no_depth_return: false\n",
      "ok.yaml", {});
  const ObjectSpec& o = m.objects.at(0);
  ASSERT_EQ(o.parts.size(), 5u);  // the cylinder, the ring's four sectors
  EXPECT_EQ(o.no_return_fraction, 1.0);
  EXPECT_FALSE(o.parts[0].no_return_fraction.has_value());
  for (std::size_t i = 1; i < o.parts.size(); ++i) EXPECT_EQ(o.parts[i].no_return_fraction, 0.0);
  // In the world: the parts say which of them returns depth.
  BulletWorld world;
  world.add_object(o, Eigen::Isometry3d::Identity());
  const SimObject seen = world.objects().at(0);
  EXPECT_EQ(seen.part_no_return_fraction, (std::vector<double>{1, 0, 0, 0, 0}));
}

TEST(Manifest, NoDepthReturnMayBeAFractionOfThePixels) {
  auto manifest = [](const std::string& value) {
    return parse_object_manifest(
        "set: test\nobjects:\n  - name: clamp\n    mass_kg: 0.1\n"
        "    no_depth_return: " +
            value + "\n    parts:\n      - sphere: {radius_m: 0.01}\n",
        "f.yaml", {});
  };
  EXPECT_EQ(manifest("0.35").objects.at(0).no_return_fraction, 0.35);
  EXPECT_EQ(manifest("1").objects.at(0).no_return_fraction, 1.0);
  EXPECT_EQ(manifest("false").objects.at(0).no_return_fraction, 0.0);
  for (const std::string bad : {"1.5", "-0.2", "maybe"}) {
    try {
      (void)manifest(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("f.yaml:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("no_depth_return"), std::string::npos) << e.what();
    }
  }
}

TEST(MeshErrors, MalformedObjNamesFileAndLine) {
  const auto dir = test::scratch_dir("sim_world_mesh");
  { std::ofstream(dir / "bad.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 zero\nf 1 2 3\n"; }
  try {
    (void)read_mesh(dir / "bad.obj");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.obj:3:"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)read_mesh(dir / "missing.stl"), InputError);
}

TEST(Meshes, ObjAndStlReadersAgreeOnATetrahedron) {
  const auto dir = test::scratch_dir("sim_world_tetra");
  {
    std::ofstream(dir / "t.obj") << "o a\nv 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\n"
                                 << "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    std::ofstream stl(dir / "t.stl");
    stl << "solid t\n";
    const char* tris[4][3] = {{"0 0 0", "0 0.1 0", "0.1 0 0"},
                              {"0 0 0", "0.1 0 0", "0 0 0.1"},
                              {"0 0 0", "0 0 0.1", "0 0.1 0"},
                              {"0.1 0 0", "0 0.1 0", "0 0 0.1"}};
    for (auto& t : tris) {
      stl << "facet normal 0 0 0\nouter loop\n";
      for (auto* v : t) stl << "vertex " << v << "\n";
      stl << "endloop\nendfacet\n";
    }
    stl << "endsolid t\n";
  }
  const TriangleMesh obj = read_mesh(dir / "t.obj"), stl = read_mesh(dir / "t.stl");
  EXPECT_EQ(obj.vertices.size(), 4u);
  EXPECT_EQ(obj.triangles.size(), 4u);
  EXPECT_EQ(stl.triangles.size(), 4u);
  ObjectSpec spec;
  spec.name = "tetra";
  ShapePart part;
  part.kind = ShapePart::Kind::mesh;
  part.mesh_file = dir / "t.stl";
  spec.parts.push_back(part);
  const auto shape = build_object_shape(spec);
  EXPECT_EQ(shape->compound->getNumChildShapes(), 1);
  // COM of a corner tetrahedron: (a/4, a/4, a/4).
  EXPECT_NEAR(shape->T_object_com.getOrigin().x(), 0.025, 1e-4);
}

TEST(SharedMeshes, LoadAndSettleWhereTheSharedDataIsPresent) {
  if (!std::filesystem::exists(shared_data_dir() / "objects_ocrtoc_ycb" / "mug" /
                               "collision.obj") ||
      !std::filesystem::exists(shared_data_dir() / "objects_dexnet_adversarial" / "pawn.obj") ||
      !std::filesystem::exists(shared_data_dir() / "bullet3_pybullet_data" / "random_urdfs")) {
    GGTWIN_SKIP_MISSING_DATA("shared data not found under "
                             << shared_data_dir()
                             << " (set GGTWIN_SHARED_DATA); skipping the shared-mesh test");
  }
  const ObjectManifest m = load_object_manifest(std::filesystem::path(GGTWIN_SOURCE_DIR) /
                                                "objects" / "shared_meshes.yaml");
  ASSERT_EQ(m.objects.size(), 10u);
  BulletWorld world;
  const auto ids = drop_objects(world, m.objects, 11);
  ASSERT_EQ(ids.size(), m.objects.size());
  // They came to rest (settle returns at once when nothing moves), none sunk into the
  // table, most of them on it rather than on each other.
  EXPECT_TRUE(world.settle(0.5));
  int on_table = 0;
  for (const SimObject& o : world.objects()) {
    const Eigen::Vector2d z = world.object_z_range_m(o.id);
    EXPECT_GT(z.x(), world.table_top_z_m() - 0.003) << o.name << " sank into the table";
    EXPECT_LT(z.x(), world.table_top_z_m() + 0.15) << o.name << " floats";
    on_table += z.x() < world.table_top_z_m() + 0.005 ? 1 : 0;
  }
  EXPECT_GE(on_table, static_cast<int>(m.objects.size()) / 2);
  // The VHACD mug keeps its convex parts.
  EXPECT_GT(build_object_shape(m.get("ycb_mug"))->compound->getNumChildShapes(), 10);
}

TEST(PluginParams, SelectObjectsBySetAndName) {
  const Params p =
      Params::from_yaml("object_sets: [household, adversarial]\nobjects: [mug, pawn]\n", "s.yaml");
  const auto specs = BulletWorld::select_objects(p);
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[1].set, "adversarial");
  const Params bad = Params::from_yaml("object_sets: [household]\nobjects: [unicorn]\n", "s.yaml");
  try {
    (void)BulletWorld::select_objects(bad);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unicorn"), std::string::npos);
  }
}

}  // namespace
}  // namespace ggtwin::sim
