// The "raycast" depth renderer: one Bullet ray per pixel against the same triangle
// meshes the EGL backend draws (btBvhTriangleMeshShape per mesh, so both backends see
// identical geometry and differ only in how they sample it). Rays start on the near
// plane (z = near_m) and end at z = far_m, so z = near + fraction (far - near) exactly.
// Rows are split between threads; each ray tests every instance whose world AABB it
// crosses with btCollisionWorld::rayTestSingle (no broadphase: thread-safe, read-only).
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <thread>

#include "ggtwin/error.h"
#include "ggtwin/sim/bullet_conversions.h"
#include "render_backends.h"

namespace ggtwin::sim::detail {
namespace {

struct MeshShape {
  std::shared_ptr<const RenderMesh> mesh;  // keeps the vertex/index arrays alive
  std::unique_ptr<btTriangleIndexVertexArray> array;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  bool used = false;
};

struct Target {
  std::unique_ptr<btCollisionObject> object;
  btVector3 lo, hi;  // world AABB
};

// Slab test of the segment from + s (to - from), s in [0, 1], against an AABB.
bool segment_hits_box(const btVector3& from, const btVector3& inv_dir, const btVector3& lo,
                      const btVector3& hi, btScalar max_s) {
  btScalar t0 = 0, t1 = max_s;
  for (int a = 0; a < 3; ++a) {
    btScalar ta = (lo[a] - from[a]) * inv_dir[a];
    btScalar tb = (hi[a] - from[a]) * inv_dir[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

class RaycastRenderer final : public DepthRenderer {
 public:
  explicit RaycastRenderer(const DepthRendererOptions& o) : options_(o) {
    threads_ = std::max(1, o.raycast_threads);
  }
  [[nodiscard]] std::string name() const override { return "raycast"; }
  [[nodiscard]] std::string description() const override {
    return "Bullet ray casting on the CPU, " + std::to_string(threads_) + " thread(s)";
  }

  RenderedDepth render(const std::vector<RenderInstance>& scene, const CameraIntrinsics& k,
                       const Eigen::Isometry3d& T_base_camera) override {
    if (!k.valid()) throw InputError("raycast depth renderer: invalid intrinsics");
    for (auto& [key, m] : shapes_) m.used = false;
    std::vector<Target> targets;
    targets.reserve(scene.size());
    for (std::size_t i = 0; i < scene.size(); ++i) {
      const RenderInstance& inst = scene[i];
      MeshShape& ms = shape(inst);
      ms.used = true;
      Target t;
      t.object = std::make_unique<btCollisionObject>();
      t.object->setCollisionShape(ms.shape.get());
      t.object->setWorldTransform(to_bt(inst.T_base_mesh));
      t.object->setUserIndex(inst.no_return_level);
      ms.shape->getAabb(t.object->getWorldTransform(), t.lo, t.hi);
      targets.push_back(std::move(t));
    }
    // Nearest first, so that the closest hit so far prunes the farther boxes.
    const btVector3 eye(static_cast<btScalar>(T_base_camera.translation().x()),
                        static_cast<btScalar>(T_base_camera.translation().y()),
                        static_cast<btScalar>(T_base_camera.translation().z()));
    auto box_distance = [&](const Target& t) {
      btVector3 c = eye;
      c.setMax(t.lo);
      c.setMin(t.hi);
      return (c - eye).length2();
    };
    std::sort(targets.begin(), targets.end(),
              [&](const Target& a, const Target& b) { return box_distance(a) < box_distance(b); });
    for (auto it = shapes_.begin(); it != shapes_.end();)
      it = it->second.used ? std::next(it) : shapes_.erase(it);

    RenderedDepth out;
    out.depth = DepthImage(k.width, k.height);
    out.no_return.assign(out.depth.depth_m.size(), 0);
    const double near = options_.near_m, far = options_.far_m;
    const Eigen::Matrix3d R = T_base_camera.linear();
    const Eigen::Vector3d o = T_base_camera.translation();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    auto rows = [&](int r0, int r1) {
      btTransform from_t, to_t;
      from_t.setIdentity();
      to_t.setIdentity();
      for (int v = r0; v < r1; ++v)
        for (int u = 0; u < k.width; ++u) {
          const Eigen::Vector3d d = R * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
          const Eigen::Vector3d a = o + near * d, b = o + far * d;
          const btVector3 from(static_cast<btScalar>(a.x()), static_cast<btScalar>(a.y()),
                               static_cast<btScalar>(a.z()));
          const btVector3 to(static_cast<btScalar>(b.x()), static_cast<btScalar>(b.y()),
                             static_cast<btScalar>(b.z()));
          const btVector3 dir = to - from;
          const btScalar big = std::numeric_limits<btScalar>::max();
          const btVector3 inv(dir.x() != 0 ? 1 / dir.x() : big, dir.y() != 0 ? 1 / dir.y() : big,
                              dir.z() != 0 ? 1 / dir.z() : big);
          btCollisionWorld::ClosestRayResultCallback cb(from, to);
          from_t.setOrigin(from);
          to_t.setOrigin(to);
          for (const Target& t : targets) {
            if (!segment_hits_box(from, inv, t.lo, t.hi, cb.m_closestHitFraction)) continue;
            btCollisionWorld::rayTestSingle(from_t, to_t, t.object.get(),
                                            t.object->getCollisionShape(),
                                            t.object->getWorldTransform(), cb);
          }
          const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) +
                                static_cast<std::size_t>(u);
          if (cb.hasHit()) {
            out.depth.depth_m[i] = static_cast<float>(
                near + static_cast<double>(cb.m_closestHitFraction) * (far - near));
            out.no_return[i] = static_cast<std::uint8_t>(cb.m_collisionObject->getUserIndex());
          } else {
            out.depth.depth_m[i] = nan;
          }
        }
    };
    const int n = std::min(threads_, k.height);
    std::vector<std::thread> pool;
    for (int t = 1; t < n; ++t) pool.emplace_back(rows, k.height * t / n, k.height * (t + 1) / n);
    rows(0, k.height / n);
    for (auto& th : pool) th.join();
    return out;
  }

 private:
  MeshShape& shape(const RenderInstance& inst) {
    auto it = shapes_.find(inst.mesh_key);
    if (it != shapes_.end()) return it->second;
    MeshShape ms;
    ms.mesh = inst.mesh;
    btIndexedMesh im;
    im.m_numTriangles = static_cast<int>(ms.mesh->triangles.size());
    im.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(ms.mesh->triangles.data());
    im.m_triangleIndexStride = 3 * sizeof(std::uint32_t);
    im.m_numVertices = static_cast<int>(ms.mesh->vertices.size());
    im.m_vertexBase = reinterpret_cast<const unsigned char*>(ms.mesh->vertices.data());
    im.m_vertexStride = 3 * sizeof(float);
    im.m_indexType = PHY_INTEGER;
    im.m_vertexType = PHY_FLOAT;
    ms.array = std::make_unique<btTriangleIndexVertexArray>();
    ms.array->addIndexedMesh(im, PHY_INTEGER);
    ms.shape = std::make_unique<btBvhTriangleMeshShape>(ms.array.get(), true);
    ms.shape->setMargin(0);  // tight AABBs (the margin only pads them for triangle meshes)
    return shapes_.emplace(inst.mesh_key, std::move(ms)).first->second;
  }

  DepthRendererOptions options_;
  int threads_ = 2;
  std::map<std::uint64_t, MeshShape> shapes_;
};

}  // namespace

std::unique_ptr<DepthRenderer> make_raycast_renderer(const DepthRendererOptions& options) {
  return std::make_unique<RaycastRenderer>(options);
}

}  // namespace ggtwin::sim::detail
