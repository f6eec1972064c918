// `decomposition: hacd`: HACD splits a non-convex mesh into convex hulls that fit it
// much better than one hull, deterministically, and fast enough for Dex-Net meshes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include "ggtwin/error.h"
#include "ggtwin/shared_data.h"
#include "ggtwin/sim/box_drop.h"
#include "ggtwin/sim/bullet_world.h"
#include "ggtwin/sim/mesh_hacd.h"
#include "ggtwin/sim/object_manifest.h"
#include "support/skip_in_ci.h"
#include "test_paths.h"

namespace ggtwin::sim {
namespace {

constexpr double kVoxel_m = 0.01;

// An L-shaped prism made of 1 cm voxels: an outer 10 x 10 square in x-z, arms 2 voxels
// thick, 4 voxels deep along y. Written as the closed surface of the voxels (shared
// vertices, outward quads split into triangles).
bool in_l(int x, int y, int z) {
  return y >= 0 && y < 4 && x >= 0 && z >= 0 && ((z < 2 && x < 10) || (x < 2 && z < 10));
}
constexpr double kLVolume_m3 = (2 * 10 + 2 * 8) * 4 * kVoxel_m * kVoxel_m * kVoxel_m;
// Its convex hull: the 10 x 10 square less the corner triangle beyond (10,2)-(2,10).
constexpr double kLHullVolume_m3 = (100.0 - 0.5 * 8 * 8) * 4 * kVoxel_m * kVoxel_m * kVoxel_m;

std::filesystem::path write_l_obj() {
  // A folder per process: the tests using it run side by side.
  const auto file = test::scratch_dir("sim_world_hacd_" + std::to_string(getpid())) / "l_shape.obj";
  std::map<std::array<int, 3>, int> index;
  std::vector<std::array<int, 3>> verts;
  std::vector<std::array<int, 3>> tris;
  auto vid = [&](std::array<int, 3> p) {
    const auto [it, fresh] = index.emplace(p, static_cast<int>(verts.size()) + 1);
    if (fresh) verts.push_back(p);
    return it->second;
  };
  for (int x = 0; x < 10; ++x)
    for (int y = 0; y < 4; ++y)
      for (int z = 0; z < 10; ++z) {
        if (!in_l(x, y, z)) continue;
        for (int a = 0; a < 3; ++a)
          for (int sgn : {-1, 1}) {
            std::array<int, 3> n = {x, y, z};
            n[static_cast<std::size_t>(a)] += sgn;
            if (in_l(n[0], n[1], n[2])) continue;
            const auto b = static_cast<std::size_t>((a + 1) % 3);
            const auto c = static_cast<std::size_t>((a + 2) % 3);
            std::array<int, 4> q;
            const int corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            for (int k = 0; k < 4; ++k) {
              std::array<int, 3> p = {x, y, z};
              p[static_cast<std::size_t>(a)] += sgn > 0 ? 1 : 0;
              p[b] += corners[k][0];
              p[c] += corners[k][1];
              q[static_cast<std::size_t>(k)] = vid(p);
            }
            if (sgn > 0) {
              tris.push_back({q[0], q[1], q[2]});
              tris.push_back({q[0], q[2], q[3]});
            } else {
              tris.push_back({q[0], q[2], q[1]});
              tris.push_back({q[0], q[3], q[2]});
            }
          }
      }
  std::ofstream out(file);
  for (const auto& v : verts)
    out << "v " << v[0] * kVoxel_m << " " << v[1] * kVoxel_m << " " << v[2] * kVoxel_m << "\n";
  for (const auto& t : tris) out << "f " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return file;
}

// Volume of the union of the hulls (one per group), by sampling a 1 mm grid: a point is
// inside a hull when it is behind every face plane (oriented away from the centroid).
double union_volume(const TriangleMesh& hulls) {
  struct Plane {
    Eigen::Vector3d n;
    double d;
  };
  std::vector<std::vector<Plane>> planes;
  for (const auto& g : hulls.groups) {
    const std::set<int> in(g.begin(), g.end());
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int i : g) centroid += hulls.vertices[static_cast<std::size_t>(i)];
    centroid /= static_cast<double>(g.size());
    std::vector<Plane>& ps = planes.emplace_back();
    for (const auto& t : hulls.triangles) {
      if (!in.count(t[0])) continue;
      const Eigen::Vector3d& a = hulls.vertices[static_cast<std::size_t>(t[0])];
      Eigen::Vector3d n = (hulls.vertices[static_cast<std::size_t>(t[1])] - a)
                              .cross(hulls.vertices[static_cast<std::size_t>(t[2])] - a);
      if (n.norm() < 1e-15) continue;
      n.normalize();
      if (n.dot(centroid - a) > 0) n = -n;
      ps.push_back({n, n.dot(a)});
    }
  }
  constexpr double h = 0.001;
  long inside = 0;
  for (double x = -0.01 + h / 2; x < 0.11; x += h)
    for (double y = -0.01 + h / 2; y < 0.05; y += h)
      for (double z = -0.01 + h / 2; z < 0.11; z += h) {
        const Eigen::Vector3d p(x, y, z);
        for (const auto& ps : planes) {
          bool all = !ps.empty();
          for (const auto& pl : ps) all = all && pl.n.dot(p) <= pl.d;
          if (all) {
            ++inside;
            break;
          }
        }
      }
  return static_cast<double>(inside) * h * h * h;
}

TEST(Hacd, LShapeSplitsIntoHullsCloseToItsVolume) {
  const TriangleMesh mesh = read_mesh(write_l_obj());
  const TriangleMesh hulls = hacd_decompose(mesh, HacdOptions{}, "l_shape");
  EXPECT_GE(hulls.groups.size(), 2u);
  EXPECT_LE(hulls.groups.size(), 16u);
  const double v = union_volume(hulls);
  EXPECT_LT(std::abs(v - kLVolume_m3), 0.25 * (kLHullVolume_m3 - kLVolume_m3))
      << "union " << v << " m3, true " << kLVolume_m3 << ", one hull " << kLHullVolume_m3;
  // max_hulls caps the count.
  HacdOptions one;
  one.max_hulls = 1;
  EXPECT_EQ(hacd_decompose(mesh, one, "l_shape").groups.size(), 1u);
}

TEST(Hacd, SameMeshGivesTheSameHulls) {
  const TriangleMesh mesh = read_mesh(write_l_obj());
  const TriangleMesh a = hacd_decompose(mesh, HacdOptions{}, "l");
  const TriangleMesh b = hacd_decompose(mesh, HacdOptions{}, "l");
  ASSERT_EQ(a.groups, b.groups);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) EXPECT_EQ(a.vertices[i], b.vertices[i]);
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(Hacd, ManifestBuildsOneChildPerHull) {
  const auto file = write_l_obj();
  const ObjectManifest m = parse_object_manifest(
      "set: t\nobjects:\n  - name: l_shape\n    mass_kg: 0.1\n    parts:\n"
      "      - mesh: {file: " +
          file.string() +
          ", decomposition: hacd, max_hulls: 8, "
          "concavity_m: 0.005}\n",
      "t.yaml", file.parent_path());
  const ShapePart& p = m.objects[0].parts[0];
  EXPECT_EQ(p.max_hulls, 8);
  EXPECT_DOUBLE_EQ(p.concavity_m, 0.005);
  HacdOptions o;
  o.max_hulls = 8;
  o.concavity = 0.005;
  const auto n = hacd_decompose(read_mesh(file), o, "l").groups.size();
  EXPECT_EQ(
      static_cast<std::size_t>(build_object_shape(m.objects[0])->compound->getNumChildShapes()), n);
}

std::string error_of(const std::string& mesh_keys) {
  const auto file = write_l_obj();
  try {
    (void)parse_object_manifest(
        "set: t\nobjects:\n  - name: l_shape\n    mass_kg: 0.1\n"
        "    parts:\n      - mesh: {file: " +
            file.string() + ", " + mesh_keys + "}\n",
        "bad.yaml", file.parent_path());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Hacd, BadOptionsAreConfigErrors) {
  const std::string e = error_of("decomposition: hacd, max_hulls: 0");
  EXPECT_NE(e.find("bad.yaml:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("max_hulls must be in [1, 256]"), std::string::npos) << e;
  EXPECT_NE(error_of("decomposition: hacd, concavity_m: -0.01").find("positive"),
            std::string::npos);
  EXPECT_NE(error_of("decomposition: hacd, concavity_m: lots").find("lots"), std::string::npos);
  EXPECT_NE(error_of("decomposition: hull, max_hulls: 4").find("'hacd' only"), std::string::npos);
  EXPECT_NE(error_of("decomposition: vhacd").find("'hull', 'given' or 'hacd'"), std::string::npos);
}

TEST(Hacd, DexNetMeshLoadsQuicklyAndSettles) {
  const auto file = find_shared_data("objects_dexnet_adversarial/pawn.obj");
  if (!file) {
    GGTWIN_SKIP_MISSING_DATA("objects_dexnet_adversarial/pawn.obj not found under "
                             << shared_data_dir()
                             << " (set GGTWIN_SHARED_DATA); skipping the HACD Dex-Net test");
  }
  ObjectSpec spec;
  spec.name = "pawn";
  spec.set = "test";
  spec.mass_kg = 0.04;
  ShapePart part;
  part.kind = ShapePart::Kind::mesh;
  part.mesh_file = *file;
  part.decomposition = "hacd";
  spec.parts.push_back(part);
  const auto t0 = std::chrono::steady_clock::now();
  const auto shape = build_object_shape(spec);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 3.0) << "HACD took " << s << " s";
  EXPECT_GE(shape->compound->getNumChildShapes(), 2);
  EXPECT_LE(shape->compound->getNumChildShapes(), 16);
  std::cout << "pawn: " << shape->compound->getNumChildShapes() << " hulls in " << s << " s\n";
  BulletWorld world;
  ASSERT_EQ(drop_objects(world, {spec}, 5).size(), 1u);
  EXPECT_TRUE(world.settle(2.0));
  const Eigen::Vector3d p = world.objects().at(0).T_base_object.translation();
  EXPECT_GT(p.z(), world.table_top_z_m() - 0.01);
  EXPECT_LT(p.z(), world.table_top_z_m() + 0.15);
}

}  // namespace
}  // namespace ggtwin::sim
