// A triangle-mesh view of a Bullet world's collision shapes, for the depth renderers
// (render_depth.h). Primitives are tessellated leanly (software rasterisers pay about
// 0.55 us per triangle), convex hulls become their hull faces, compounds are merged into
// one mesh in the compound's frame (except objects whose parts differ in
// no_depth_return: one instance per part). Meshes are cached per shape.
//
// Geometry conventions: boxes and cylinders use Bullet's extents with margin (the sizes
// they were built with); spheres and capsules their radius; hulls are drawn as the hull
// of their points, not inflated by the 1 mm collision margin (kObjectMargin_m).
#pragma once

#include <btBulletCollisionCommon.h>

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

namespace ggtwin::sim {

class PhysicsWorld;

struct RenderMesh {
  std::vector<Eigen::Vector3f> vertices;                // in the shape's frame, metres
  std::vector<std::array<std::uint32_t, 3>> triangles;  // indices into vertices
  // Every triangle is wound counter-clockwise seen from outside a closed convex piece
  // (a union of such pieces for compounds): the renderer may cull back faces, which
  // can never be the nearest surface. False for planes and triangle meshes.
  bool closed_outward = false;
  [[nodiscard]] std::size_t triangle_count() const { return triangles.size(); }
  void append(const RenderMesh& other, const Eigen::Isometry3d& T_this_other);
};

struct TessellationOptions {
  int round_slices = 16;             // around the axis of spheres, cylinders, capsules
  int sphere_stacks = 8;             // pole to pole (capsules: per hemisphere, half of it)
  double plane_half_extent_m = 5.0;  // a btStaticPlaneShape becomes a square this big
};

// The mesh of `shape` in its own frame. Supported: box, sphere, cylinder (X/Y/Z),
// capsule (X/Y/Z), cone, convex hull, convex polyhedra, any other convex shape (by its
// support function), compound, static plane, concave triangle meshes. Others (e.g.
// heightfields) -> InputError naming the shape type.
RenderMesh tessellate_shape(const btCollisionShape& shape, const TessellationOptions& options = {});

// One mesh placed in the world.
struct RenderInstance {
  std::shared_ptr<const RenderMesh> mesh;
  std::uint64_t mesh_key =
      0;  // unique in the process per built mesh: GPU buffers may be cached by it
  Eigen::Isometry3d T_base_mesh = Eigen::Isometry3d::Identity();
  // Black/reflective: the share of this surface's pixels that return no depth, as
  // no_return_level() encodes it (0: all return; kNoReturnAll: none do).
  std::uint8_t no_return_level = 0;
  const btCollisionObject* body = nullptr;
};

inline constexpr std::uint8_t kNoReturnAll = 255;
// A no-return fraction in [0, 1] as the level the renderers write per pixel: the
// nearest of 255 steps, with any fraction above 0 at least one step (so it still
// drops pixels) and only 1 itself the level where every pixel drops.
std::uint8_t no_return_level(double fraction);

// Meshes by shape. A shape pointer that now holds a different shape (freed and reused)
// is detected by a fingerprint (type, local AABB, child/point count) and rebuilt.
class RenderMeshCache {
 public:
  explicit RenderMeshCache(TessellationOptions options = {});
  // The cached mesh of `shape`; *key receives its mesh key.
  std::shared_ptr<const RenderMesh> get(const btCollisionShape& shape, std::uint64_t* key);
  // Drops meshes not asked for since the last call (shapes that left the world).
  void prune_unused();
  [[nodiscard]] std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::array<double, 8> fingerprint;
    std::shared_ptr<const RenderMesh> mesh;
    std::uint64_t key = 0;
    bool used = false;
  };
  TessellationOptions options_;
  std::map<const btCollisionShape*, Entry> entries_;
};

// Every collision object of the world (table, objects, robot links): its cached mesh and
// pose, with the objects' no_depth_return flags. Shapes with no triangles are skipped.
// Drops cached meshes of shapes no longer in the world.
// include_robot_links = false leaves the arm and gripper out of the picture (a camera
// whose view the gripper would block, for experiments that want the scene alone).
std::vector<RenderInstance> collect_render_scene(PhysicsWorld& world, RenderMeshCache& cache,
                                                 bool include_robot_links = true);

// Sum of the instances' triangles.
std::size_t triangle_count(const std::vector<RenderInstance>& scene);

}  // namespace ggtwin::sim
