// SR300 imperfections: minimum range, edges, projector shadow, noise and its seeding,
// quantisation, no-return objects.
#include "ggtwin/sim/sr300_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "camera_test_util.h"
#include "ggtwin/sim/render_mesh.h"

namespace ggtwin::sim {
namespace {

using test::at;
using test::box_spec;

std::unique_ptr<DepthRenderer> raycast() {
  DepthRendererOptions o;
  o.backend = "raycast";
  return make_depth_renderer(o);
}

// A 10 x 10 x h box on the table under a camera looking down from 0.5 m.
RenderedDepth box_view(DepthRenderer& r, double box_height_m, double no_return_fraction = 0.0,
                       double camera_height_m = 0.5) {
  BulletWorld world;
  world.add_object(box_spec({0.1, 0.1, box_height_m}, no_return_fraction),
                   at(0.45, 0.0, box_height_m / 2));
  RenderMeshCache cache;
  return r.render(collect_render_scene(world, cache), sr300_intrinsics(),
                  test::looking_down(camera_height_m));
}

int count_nan(const DepthImage& d) {
  int n = 0;
  for (float z : d.depth_m) n += std::isnan(z) ? 1 : 0;
  return n;
}

TEST(Sr300, NoiseOffGivesTheGeometricDepthWithin1mm) {
  auto r = raycast();
  const CameraIntrinsics k = sr300_intrinsics();
  Sr300Options o;  // defaults, noise off: quantisation, edges and shadow stay on
  o.noise = false;
  const DepthImage d = apply_sr300_model(box_view(*r, 0.05), k, o, 1, 0);
  // Box top at 0.45 m below the camera, the table at 0.5 m.
  EXPECT_NEAR(d.at(static_cast<int>(k.cy), static_cast<int>(k.cx)), 0.45, 1e-3);
  EXPECT_NEAR(d.at(10, 10), 0.50, 1e-3);
  const float q = d.at(10, 10) / static_cast<float>(o.depth_unit_m);
  EXPECT_NEAR(q, std::round(q), 1e-2);  // a multiple of the depth unit
}

TEST(Sr300, NothingValidCloserThan150mm) {
  auto r = raycast();
  const CameraIntrinsics k = sr300_intrinsics();
  const Sr300Options o = Sr300Options::ideal();
  // Box top 0.12 m from the camera (camera 0.2 m above the table, box 0.08 m tall).
  const RenderedDepth clean = box_view(*r, 0.08, 0.0, 0.2);
  EXPECT_NEAR(clean.depth.at(static_cast<int>(k.cy), static_cast<int>(k.cx)), 0.12, 1e-4);
  const DepthImage d = apply_sr300_model(clean, k, o, 1, 0);
  int valid_close = 0, valid = 0;
  for (float z : d.depth_m) {
    if (!std::isfinite(z)) continue;
    ++valid;
    valid_close += z < 0.15f ? 1 : 0;
  }
  EXPECT_EQ(valid_close, 0);
  EXPECT_TRUE(std::isnan(d.at(static_cast<int>(k.cy), static_cast<int>(k.cx))));
  EXPECT_GT(valid, 50000);  // the table at 0.2 m stays
  EXPECT_NEAR(d.at(5, 5), 0.2, 1e-4);
}

TEST(Sr300, InvalidPixelsAtADepthEdge) {
  auto r = raycast();
  const CameraIntrinsics k = sr300_intrinsics();
  const RenderedDepth clean = box_view(*r, 0.05);
  Sr300Options o = Sr300Options::ideal();
  EXPECT_EQ(count_nan(apply_sr300_model(clean, k, o, 1, 0)), 0);
  o.edge_invalidation = true;
  const DepthImage d = apply_sr300_model(clean, k, o, 1, 0);
  // The box's top edge at y = +-0.05 m projects to rows cy -+ fy 0.05 / 0.45; its
  // silhouette on the table is a ring one pixel wide on each side.
  const int row = static_cast<int>(std::lround(k.cy));
  int nan_in_row = 0;
  for (int u = 0; u < k.width; ++u) nan_in_row += std::isnan(d.at(row, u)) ? 1 : 0;
  EXPECT_GE(nan_in_row, 4);
  EXPECT_LE(nan_in_row, 6);
  EXPECT_FALSE(std::isnan(d.at(row, static_cast<int>(k.cx))));  // interior of the box
  EXPECT_FALSE(std::isnan(d.at(row, 5)));                       // the table far from it
  const int nan_total = count_nan(d);
  EXPECT_GT(nan_total, 4 * 100);
  EXPECT_LT(nan_total, 4 * 4 * 120);
}

TEST(Sr300, ProjectorShadowBesideATallObject) {
  auto r = raycast();
  const CameraIntrinsics k = sr300_intrinsics();
  const RenderedDepth clean = box_view(*r, 0.10);
  Sr300Options o = Sr300Options::ideal();
  o.projector_shadow = true;
  o.emitter_baseline_m = 0.02;  // emitter to the right (+x): shadow on the box's left
  const DepthImage d = apply_sr300_model(clean, k, o, 1, 0);
  const int row = static_cast<int>(std::lround(k.cy));
  // Box top at 0.40 m, table at 0.5 m: shadow width fx b (1/0.4 - 1/0.5) = 4.7 px.
  const double expected_px = k.fx * 0.02 * (1 / 0.4 - 1 / 0.5);
  int left = 0, right = 0;
  for (int u = 0; u < k.width; ++u)
    if (std::isnan(d.at(row, u))) (u < k.cx ? left : right)++;
  EXPECT_NEAR(left, expected_px, 1.0);
  EXPECT_EQ(right, 0);
  o.emitter_baseline_m = -0.02;  // emitter to the left: shadow on the right
  const DepthImage m = apply_sr300_model(clean, k, o, 1, 0);
  left = right = 0;
  for (int u = 0; u < k.width; ++u)
    if (std::isnan(m.at(row, u))) (u < k.cx ? left : right)++;
  EXPECT_EQ(left, 0);
  EXPECT_NEAR(right, expected_px, 1.0);
}

bool same_bits(const DepthImage& a, const DepthImage& b) {
  return a.depth_m.size() == b.depth_m.size() &&
         std::memcmp(a.depth_m.data(), b.depth_m.data(), a.depth_m.size() * sizeof(float)) == 0;
}

TEST(Sr300, SameSeedGivesTheSameNoisyFrame) {
  auto r = raycast();
  const CameraIntrinsics k = sr300_intrinsics();
  const RenderedDepth clean = box_view(*r, 0.05);
  const Sr300Options o;  // everything on
  const DepthImage a = apply_sr300_model(clean, k, o, 42, 7);
  const DepthImage b = apply_sr300_model(clean, k, o, 42, 7);
  EXPECT_TRUE(same_bits(a, b));
  EXPECT_FALSE(same_bits(a, apply_sr300_model(clean, k, o, 43, 7)));  // another seed
  EXPECT_FALSE(same_bits(a, apply_sr300_model(clean, k, o, 42, 8)));  // another frame
}

TEST(Sr300, NoiseGrowsWithDistanceAsDocumented) {
  auto r = raycast();
  const CameraIntrinsics k = sr300_intrinsics(160, 120);
  Sr300Options o = Sr300Options::ideal();
  o.noise = true;
  BulletWorld world;
  RenderMeshCache cache;
  const auto scene = collect_render_scene(world, cache);  // the table alone
  for (double h : {0.3, 0.9}) {
    const RenderedDepth clean = r->render(scene, k, test::looking_down(h));
    double sum = 0, sum2 = 0;
    int n = 0;
    for (std::uint64_t f = 0; f < 10; ++f) {
      const DepthImage d = apply_sr300_model(clean, k, o, 3, f);
      for (std::size_t i = 0; i < d.depth_m.size(); ++i) {
        if (!std::isfinite(d.depth_m[i])) continue;  // beyond the table's edge
        const double e = d.depth_m[i] - clean.depth.depth_m[i];
        sum += e;
        sum2 += e * e;
        ++n;
      }
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    const double sigma = o.noise_sigma_base_m + o.noise_sigma_quadratic_per_m2 * h * h;
    EXPECT_NEAR(sd, sigma, 0.03 * sigma) << "at " << h << " m";
    EXPECT_NEAR(mean, 0.0, 0.03 * sigma);
  }
}

TEST(Sr300, NoDepthReturnObjectGivesNaN) {
  auto r = raycast();
  const CameraIntrinsics k = sr300_intrinsics();
  const RenderedDepth clean = box_view(*r, 0.05, 1.0);
  const DepthImage d = apply_sr300_model(clean, k, Sr300Options::ideal(), 1, 0);
  EXPECT_TRUE(std::isnan(d.at(static_cast<int>(k.cy), static_cast<int>(k.cx))));
  EXPECT_NEAR(d.at(10, 10), 0.5, 1e-4);
  // The box covers about (fx 0.1 / 0.45)^2 pixels, all of them NaN.
  const double area = std::pow(k.fx * 0.1 / 0.45, 2);
  EXPECT_NEAR(count_nan(d), area, 0.05 * area);
}

TEST(Sr300, NoDepthReturnObjectGivesNaNWithEgl) {
  GGTWIN_RENDERER_OR_SKIP(egl, "egl");
  const CameraIntrinsics k = sr300_intrinsics();
  const DepthImage d = apply_sr300_model(box_view(*egl, 0.05, 1.0), k, Sr300Options::ideal(), 1, 0);
  EXPECT_TRUE(std::isnan(d.at(static_cast<int>(k.cy), static_cast<int>(k.cx))));
  EXPECT_NEAR(d.at(10, 10), 0.5, 1e-4);
  const double area = std::pow(k.fx * 0.1 / 0.45, 2);
  EXPECT_NEAR(count_nan(d), area, 0.05 * area);
}

// A surface that returns depth on part of its pixels: about that fraction of the box
// drops, in whole cells of no_return_cell_px, differently each frame and the same
// again for the same seed and frame.
void expect_a_partial_surface_drops_its_fraction_in_patches(DepthRenderer& r) {
  const CameraIntrinsics k = sr300_intrinsics();
  const RenderedDepth clean = box_view(r, 0.05, 0.4);
  const double area = std::pow(k.fx * 0.1 / 0.45, 2);
  Sr300Options o = Sr300Options::ideal();
  const DepthImage a = apply_sr300_model(clean, k, o, 7, 0);
  EXPECT_NEAR(count_nan(a), 0.4 * area, 0.1 * area);
  EXPECT_NEAR(a.at(10, 10), 0.5, 1e-4);  // the table returns depth
  const DepthImage again = apply_sr300_model(clean, k, o, 7, 0);
  const DepthImage next = apply_sr300_model(clean, k, o, 7, 1);
  int same = 0, differ = 0;
  for (std::size_t i = 0; i < a.depth_m.size(); ++i) {
    same += std::isnan(a.depth_m[i]) == std::isnan(again.depth_m[i]) ? 1 : 0;
    differ += std::isnan(a.depth_m[i]) != std::isnan(next.depth_m[i]) ? 1 : 0;
  }
  EXPECT_EQ(same, static_cast<int>(a.depth_m.size()));
  EXPECT_GT(differ, 0.2 * area);
  // Patches: inside the box, a dropped pixel's cell-mates are dropped too.
  const int c = o.no_return_cell_px;
  const int u0 = static_cast<int>(k.cx) / c * c, v0 = static_cast<int>(k.cy) / c * c;
  for (int cv = -4; cv < 4; ++cv) {
    for (int cu = -4; cu < 4; ++cu) {
      const int v = v0 + cv * c, u = u0 + cu * c;
      for (int i = 0; i < c * c; ++i)
        EXPECT_EQ(std::isnan(a.at(v, u)), std::isnan(a.at(v + i / c, u + i % c)))
            << "cell at (" << u << ", " << v << ")";
    }
  }
}

TEST(Sr300, APartialNoReturnSurfaceDropsItsFractionInPatches) {
  auto r = raycast();
  expect_a_partial_surface_drops_its_fraction_in_patches(*r);
}

TEST(Sr300, APartialNoReturnSurfaceDropsItsFractionInPatchesWithEgl) {
  GGTWIN_RENDERER_OR_SKIP(egl, "egl");
  expect_a_partial_surface_drops_its_fraction_in_patches(*egl);
}

TEST(RenderMesh, NoReturnLevelsKeepEveryFractionAboveZeroDropping) {
  EXPECT_EQ(no_return_level(0.0), 0);
  EXPECT_EQ(no_return_level(-1.0), 0);
  EXPECT_EQ(no_return_level(0.0001), 1);
  EXPECT_EQ(no_return_level(0.5), 128);
  EXPECT_EQ(no_return_level(0.9999), kNoReturnAll - 1);
  EXPECT_EQ(no_return_level(1.0), kNoReturnAll);
}

// Two 5 x 10 cm boxes side by side in one object: the one at -x flagged black (the
// object's flag), the one at +x overriding it (a screwdriver's metal shaft).
void expect_only_the_black_part_vanishes(DepthRenderer& r) {
  ObjectSpec o = box_spec({0.05, 0.1, 0.04}, 1.0);
  o.parts[0].T_object_part.translation() = Eigen::Vector3d(-0.03, 0, 0);
  ShapePart shaft = o.parts[0];
  shaft.T_object_part.translation() = Eigen::Vector3d(0.03, 0, 0);
  shaft.no_return_fraction = 0.0;
  o.parts.push_back(shaft);
  BulletWorld world;
  world.add_object(o, at(0.45, 0.0, 0.02));
  RenderMeshCache cache;
  const CameraIntrinsics k = sr300_intrinsics();
  const Eigen::Isometry3d T_base_camera = test::looking_down(0.5);
  const DepthImage d =
      apply_sr300_model(r.render(collect_render_scene(world, cache), k, T_base_camera), k,
                        Sr300Options::ideal(), 1, 0);
  auto depth_over = [&](double x_m) {  // at base (x_m, 0, box top)
    const Eigen::Vector2d uv = k.project(T_base_camera.inverse() * Eigen::Vector3d(x_m, 0, 0.04));
    return d.at(static_cast<int>(std::lround(uv.y())), static_cast<int>(std::lround(uv.x())));
  };
  EXPECT_TRUE(std::isnan(depth_over(0.45 - 0.03)));
  EXPECT_NEAR(depth_over(0.45 + 0.03), 0.46, 1e-3);
  EXPECT_NEAR(d.at(10, 10), 0.5, 1e-4);
  // Only the black half is missing: (fx 0.05 / 0.46) x (fx 0.1 / 0.46) pixels.
  const double area = (k.fx * 0.05 / 0.46) * (k.fx * 0.1 / 0.46);
  EXPECT_NEAR(count_nan(d), area, 0.08 * area);
}

TEST(Sr300, APartOverridingItsObjectsNoReturnFlagIsSeen) {
  auto r = raycast();
  expect_only_the_black_part_vanishes(*r);
}

TEST(Sr300, APartOverridingItsObjectsNoReturnFlagIsSeenWithEgl) {
  GGTWIN_RENDERER_OR_SKIP(egl, "egl");
  expect_only_the_black_part_vanishes(*egl);
}

TEST(Sr300, FrameDropsFollowTheProbabilityAndTheSeed) {
  Sr300Options o;
  EXPECT_FALSE(sr300_frame_dropped(o, 1, 0));
  o.drop_probability = 0.25;
  int dropped = 0;
  for (std::uint64_t i = 0; i < 4000; ++i) {
    dropped += sr300_frame_dropped(o, 9, i) ? 1 : 0;
    EXPECT_EQ(sr300_frame_dropped(o, 9, i), sr300_frame_dropped(o, 9, i));
  }
  EXPECT_NEAR(dropped, 1000, 100);
}

TEST(Sr300, ParamsAreReadAndChecked) {
  const Params p = Params::from_yaml(
      "imperfections: false\nnoise: true\ndepth_unit_m: 0.001\nmin_range_m: 0.2\n", "t.yaml");
  const Sr300Options o = Sr300Options::from_params(p);
  EXPECT_TRUE(o.noise);
  EXPECT_FALSE(o.edge_invalidation);
  EXPECT_DOUBLE_EQ(o.depth_unit_m, 0.001);
  EXPECT_DOUBLE_EQ(o.min_range_m, 0.2);
  EXPECT_NO_THROW(p.require_all_used());
  EXPECT_THROW(Sr300Options::from_params(Params::from_yaml("drop_probability: 2\n", "t.yaml")),
               ConfigError);
}

}  // namespace
}  // namespace ggtwin::sim
