// Depth renderers: metric depth against analytic geometry (both backends), EGL vs
// ray-cast agreement on the household scene, tessellation, missing EGL.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "camera_test_util.h"
#include "ggtwin/sim/box_drop.h"
#include "ggtwin/sim/object_manifest.h"
#include "ggtwin/sim/render_mesh.h"

namespace ggtwin::sim {
namespace {

using test::at;
using test::box_spec;

// An axis-aligned box resting on the table, and the analytic depth of any pixel ray.
struct BoxScene {
  Eigen::Vector3d centre{0.45, 0.02, 0.03};
  Eigen::Vector3d half{0.05, 0.04, 0.03};
  // Depth (z along the optical axis) of the ray through (u, v) and which surface it hits
  // (0 none, 1 box, 2 table top).
  std::pair<double, int> expected(const CameraIntrinsics& k, const Eigen::Isometry3d& T, double u,
                                  double v) const {
    const Eigen::Vector3d o = T.translation();
    const Eigen::Vector3d d = T.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1);
    double best = std::numeric_limits<double>::infinity();
    int what = 0;
    double t0 = 0, t1 = best;
    bool hit = true;
    for (int a = 0; a < 3 && hit; ++a) {
      double ta = (centre[a] - half[a] - o[a]) / d[a], tb = (centre[a] + half[a] - o[a]) / d[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      hit = t0 <= t1;
    }
    if (hit) best = t0, what = 1;
    if (d.z() < 0) {
      const double t = -o.z() / d.z();
      const Eigen::Vector3d p = o + t * d;
      if (t < best && std::abs(p.x() - 0.45) < 0.5 && std::abs(p.y()) < 0.5) best = t, what = 2;
    }
    return {best, what};
  }
};

void expect_matches_geometry(DepthRenderer& r) {
  BulletWorld world;
  const BoxScene s;
  world.add_object(box_spec(2 * s.half), at(s.centre.x(), s.centre.y(), s.centre.z()));
  RenderMeshCache cache;
  const auto scene = collect_render_scene(world, cache);
  const CameraIntrinsics k = sr300_intrinsics(640, 480);
  // Tilted, off-centre view so that a y-flip, a half-pixel shift or a wrong cx/cy shows.
  const Eigen::Isometry3d T = test::camera_pose(
      {0.30, -0.08, 0.42}, s.centre - Eigen::Vector3d(0.30, -0.08, 0.42), {0.3, -1, 0});
  const RenderedDepth out = r.render(scene, k, T);
  ASSERT_EQ(out.depth.width, 640);
  ASSERT_EQ(out.depth.height, 480);
  int checked = 0, box_pixels = 0, bad = 0;
  double worst = 0;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const auto [z, what] = s.expected(k, T, u, v);
      bool ambiguous = false;  // ray within 0.05 px of a silhouette
      for (double du : {-0.05, 0.05})
        for (double dv : {-0.05, 0.05})
          ambiguous |= s.expected(k, T, u + du, v + dv).second != what;
      if (ambiguous) continue;
      const float got = out.depth.at(v, u);
      ++checked;
      if (what == 0) {
        if (!std::isnan(got)) ++bad;
        continue;
      }
      box_pixels += what == 1;
      const double err = std::abs(got - z);
      if (!(err < 1e-3)) ++bad;
      if (std::isfinite(err)) worst = std::max(worst, err);
    }
  EXPECT_GT(box_pixels, 2000);
  EXPECT_EQ(bad, 0) << "of " << checked << " pixels; worst error " << worst << " m";
  EXPECT_LT(worst, 1e-4) << r.description();
}

TEST(Render, EglBoxAtKnownDistanceGivesTheGeometricDepth) {
  GGTWIN_RENDERER_OR_SKIP(r, "egl");
  expect_matches_geometry(*r);
}

TEST(Render, RaycastBoxAtKnownDistanceGivesTheGeometricDepth) {
  GGTWIN_RENDERER_OR_SKIP(r, "raycast");
  expect_matches_geometry(*r);
}

TEST(Render, EglAndRaycastAgreeOnTheHouseholdScene) {
  GGTWIN_RENDERER_OR_SKIP(egl, "egl");
  GGTWIN_RENDERER_OR_SKIP(ray, "raycast");
  BulletWorld world;
  drop_objects(world, load_object_manifest(default_objects_dir() / "household.yaml").objects, 5);
  RenderMeshCache cache;
  const auto scene = collect_render_scene(world, cache);
  const CameraIntrinsics k = sr300_intrinsics(640, 480);
  for (const Eigen::Isometry3d& T :
       {test::looking_down(0.4),
        test::camera_pose({0.25, 0.1, 0.35}, {0.2, -0.1, -0.3}, {0, -1, 0})}) {
    const RenderedDepth a = egl->render(scene, k, T);
    const RenderedDepth b = ray->render(scene, k, T);
    int differ = 0, both = 0;
    std::vector<double> diffs;
    for (std::size_t i = 0; i < a.depth.depth_m.size(); ++i) {
      const float x = a.depth.depth_m[i], y = b.depth.depth_m[i];
      if (std::isnan(x) && std::isnan(y)) continue;
      if (std::isnan(x) != std::isnan(y) || std::abs(x - y) > 1e-3f) {
        ++differ;
        continue;
      }
      ++both;
      diffs.push_back(std::abs(x - y));
    }
    std::sort(diffs.begin(), diffs.end());
    ASSERT_GT(both, 200000);
    // Only silhouette pixels may differ (rasteriser vs ray-triangle edge rules).
    EXPECT_LT(differ, static_cast<int>(0.002 * k.width * k.height)) << differ << " pixels differ";
    EXPECT_LT(diffs[diffs.size() / 2], 2e-5);
    EXPECT_LT(diffs.back(), 1e-3);
  }
}

TEST(Render, MissingEglDeviceIsAClearInputError) {
  DepthRendererOptions o;
  o.backend = "egl";
  o.egl_platform = "device";
  o.egl_device = 99;
  try {
    make_depth_renderer(o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("EGL"), std::string::npos) << m;
    EXPECT_TRUE(m.find("EGL device 99 not found") != std::string::npos ||
                m.find("EGL_EXT_platform_device is not supported") != std::string::npos)
        << m;
    EXPECT_NE(m.find("raycast"), std::string::npos) << m;  // says what to do instead
  }
  o.egl_platform = "wayland";
  EXPECT_THROW(make_depth_renderer(o), InputError);
  o.backend = "vulkan";
  EXPECT_THROW(make_depth_renderer(o), InputError);
}

TEST(Tessellation, PrimitivesAreLeanAndOnTheSurface) {
  btSphereShape sphere(0.03f);
  const RenderMesh s = tessellate_shape(sphere);
  EXPECT_LE(s.triangle_count(), 300u);
  for (const auto& p : s.vertices) EXPECT_NEAR(p.norm(), 0.03, 1e-6);
  btCylinderShapeZ cyl(btVector3(0.02f, 0.02f, 0.05f));
  const RenderMesh c = tessellate_shape(cyl);
  EXPECT_LE(c.triangle_count(), 100u);
  for (const auto& p : c.vertices) {
    EXPECT_LE(std::abs(p.z()), 0.05f + 1e-6f);
    EXPECT_LE(p.head<2>().norm(), 0.02f + 1e-6f);
  }
  btCapsuleShapeX cap(0.01f, 0.04f);
  const RenderMesh k = tessellate_shape(cap);
  for (const auto& p : k.vertices) EXPECT_LE(std::abs(p.x()), 0.03f + 1e-6f);
  btBoxShape box(btVector3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(tessellate_shape(box).triangle_count(), 12u);
}

TEST(Tessellation, HullsUseTheirFacesAndCompoundsMerge) {
  btConvexHullShape hull;
  for (int i = 0; i < 8; ++i)
    hull.addPoint(
        btVector3((i & 1) ? 0.01f : -0.01f, (i & 2) ? 0.02f : -0.02f, (i & 4) ? 0.03f : -0.03f));
  hull.addPoint(btVector3(0, 0, 0));  // interior point: not a vertex of the hull
  const RenderMesh h = tessellate_shape(hull);
  EXPECT_EQ(h.vertices.size(), 8u);
  EXPECT_EQ(h.triangle_count(), 12u);
  btCompoundShape compound;
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(0.1f, 0, 0));
  compound.addChildShape(t, &hull);
  btSphereShape ball(0.01f);
  compound.addChildShape(btTransform::getIdentity(), &ball);
  const RenderMesh m = tessellate_shape(compound);
  EXPECT_EQ(m.triangle_count(), 12u + tessellate_shape(ball).triangle_count());
  float max_x = -1;
  for (const auto& p : m.vertices) max_x = std::max(max_x, p.x());
  EXPECT_NEAR(max_x, 0.11f, 1e-6f);
}

TEST(Tessellation, TheCacheRebuildsAReusedShapeAddress) {
  RenderMeshCache cache;
  btBoxShape box(btVector3(0.1f, 0.1f, 0.1f));
  std::uint64_t k1 = 0, k2 = 0, k3 = 0;
  const auto a = cache.get(box, &k1);
  const auto b = cache.get(box, &k2);
  EXPECT_EQ(a, b);
  EXPECT_EQ(k1, k2);
  box.setImplicitShapeDimensions(btVector3(0.2f, 0.1f, 0.1f));  // "a new shape, same address"
  cache.get(box, &k3);
  EXPECT_NE(k1, k3);
}

TEST(Render, HouseholdSceneIsLean) {
  BulletWorld world;
  drop_objects(world, load_object_manifest(default_objects_dir() / "household.yaml").objects, 5);
  RenderMeshCache cache;
  const auto scene = collect_render_scene(world, cache);
  EXPECT_EQ(scene.size(), 14u);  // table + 12 objects, the screwdriver as two parts
  EXPECT_LT(triangle_count(scene), 10000u);
}

}  // namespace
}  // namespace ggtwin::sim
