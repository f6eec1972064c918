// Back-face culling in the EGL renderer relies on every convex piece being wound
// counter-clockwise seen from outside (RenderMesh::closed_outward). Checked on each
// primitive and on every compound child of the shipped object sets.
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "camera_test_util.h"
#include "ggtwin/sim/box_drop.h"
#include "ggtwin/sim/bullet_world.h"
#include "ggtwin/sim/object_manifest.h"
#include "ggtwin/sim/object_shape.h"
#include "ggtwin/sim/render_mesh.h"
#include "support/skip_in_ci.h"

namespace ggtwin::sim {
namespace {

// Triangles of a convex mesh whose winding normal points towards its vertex centroid.
int inward_triangles(const RenderMesh& m) {
  Eigen::Vector3f c = Eigen::Vector3f::Zero();
  for (const auto& v : m.vertices) c += v;
  c /= static_cast<float>(m.vertices.size());
  int inward = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3f &a = m.vertices[t[0]], &b = m.vertices[t[1]], &d = m.vertices[t[2]];
    const Eigen::Vector3f n = (b - a).cross(d - a);
    inward += n.dot((a + b + d) / 3.0f - c) < 0.0f ? 1 : 0;
  }
  return inward;
}

void expect_outward(const btCollisionShape& shape, const std::string& what) {
  const RenderMesh m = tessellate_shape(shape);
  ASSERT_FALSE(m.triangles.empty()) << what;
  EXPECT_TRUE(m.closed_outward) << what;
  EXPECT_EQ(inward_triangles(m), 0) << what << ": " << m.triangles.size() << " triangles";
}

TEST(Winding, PrimitivesAreWoundOutward) {
  expect_outward(btBoxShape(btVector3(0.01f, 0.02f, 0.03f)), "box");
  expect_outward(btSphereShape(0.02f), "sphere");
  for (int up = 0; up < 3; ++up) {
    const btVector3 h(0.01f, 0.01f, 0.01f);
    expect_outward(
        up == 0
            ? static_cast<const btCollisionShape&>(btCylinderShapeX(btVector3(0.03f, 0.01f, 0.01f)))
        : up == 1
            ? static_cast<const btCollisionShape&>(btCylinderShape(btVector3(0.01f, 0.03f, 0.01f)))
            : static_cast<const btCollisionShape&>(
                  btCylinderShapeZ(btVector3(0.01f, 0.01f, 0.03f))),
        "cylinder axis " + std::to_string(up));
  }
  expect_outward(btCapsuleShapeX(0.01f, 0.04f), "capsule x");
  expect_outward(btCapsuleShape(0.01f, 0.04f), "capsule y");
  expect_outward(btCapsuleShapeZ(0.01f, 0.04f), "capsule z");
  expect_outward(btConeShapeZ(0.02f, 0.05f), "cone");
}

TEST(Winding, EveryPartOfTheShippedObjectsIsWoundOutward) {
  for (const char* set : {"household.yaml", "adversarial.yaml", "viereck.yaml"}) {
    for (const ObjectSpec& o : load_object_manifest(default_objects_dir() / set).objects) {
      const auto shape = build_object_shape(o);
      for (int k = 0; k < shape->compound->getNumChildShapes(); ++k)
        expect_outward(*shape->compound->getChildShape(k), o.name + " part " + std::to_string(k));
      EXPECT_TRUE(tessellate_shape(*shape->compound).closed_outward) << o.name;
    }
  }
}

TEST(Winding, APlaneIsNotClosed) {
  const RenderMesh m = tessellate_shape(btStaticPlaneShape(btVector3(0, 0, 1), 0));
  EXPECT_FALSE(m.closed_outward);
}

// Culling only skips faces that are never the nearest surface. A pixel exactly on a
// silhouette may have taken a back face's depth by rounding before (micrometres away from
// the front face's): a handful per frame may change by far less than the SR300's noise,
// none may change between valid and invalid. Over box drops of every shipped set, looking
// down and tilted.
TEST(Winding, CullingBackFacesKeepsTheEglDepth) {
  DepthRendererOptions o;
  o.backend = "egl";
  o.cull_back_faces = false;
  std::unique_ptr<DepthRenderer> plain, culled;
  try {
    plain = make_depth_renderer(o);
    o.cull_back_faces = true;
    culled = make_depth_renderer(o);
  } catch (const InputError& e) {
    GGTWIN_SKIP_MISSING_TOOL("no EGL display: " << e.what());
  }
  const CameraIntrinsics k = sr300_intrinsics();
  int compared = 0;
  for (const char* set : {"household.yaml", "adversarial.yaml", "viereck.yaml"}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      BulletWorld world;
      drop_objects(world, load_object_manifest(default_objects_dir() / set).objects, seed);
      RenderMeshCache cache;
      const auto scene = collect_render_scene(world, cache);
      for (const double tilt_deg : {0.0, 20.0}) {
        const double t = tilt_deg * M_PI / 180.0;
        const Eigen::Isometry3d T_base_camera =
            test::camera_pose({0.45, -0.3 * std::sin(t), 0.1 + 0.3 * std::cos(t)},
                              {0, std::sin(t), -std::cos(t)}, {0, -1, 0});
        const RenderedDepth a = plain->render(scene, k, T_base_camera);
        const RenderedDepth b = culled->render(scene, k, T_base_camera);
        ASSERT_EQ(a.depth.depth_m.size(), b.depth.depth_m.size());
        int differ = 0, valid = 0, validity_changed = 0;
        float worst_m = 0.0f;
        for (std::size_t i = 0; i < a.depth.depth_m.size(); ++i) {
          const float x = a.depth.depth_m[i], y = b.depth.depth_m[i];
          valid += std::isnan(x) ? 0 : 1;
          if (std::isnan(x) != std::isnan(y)) {
            ++validity_changed;
          } else if (!std::isnan(x) && x != y) {
            ++differ;
            worst_m = std::max(worst_m, std::abs(x - y));
          }
        }
        const std::string where = std::string(set) + " seed " + std::to_string(seed) + " tilt " +
                                  std::to_string(tilt_deg);
        EXPECT_EQ(validity_changed, 0) << where;
        EXPECT_LE(differ, 10) << where;
        EXPECT_LT(worst_m, 0.0005f) << where;
        EXPECT_GT(valid, static_cast<int>(a.depth.depth_m.size()) / 2) << where;
        EXPECT_EQ(a.no_return, b.no_return) << where;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 18);
}

}  // namespace
}  // namespace ggtwin::sim
