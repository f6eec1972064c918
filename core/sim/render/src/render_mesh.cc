// Tessellation of Bullet collision shapes and the per-shape mesh cache (render_mesh.h).
#include "ggtwin/sim/render_mesh.h"

#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "ggtwin/error.h"
#include "ggtwin/sim/bullet_conversions.h"
#include "ggtwin/sim/physics_world.h"

namespace ggtwin::sim {
namespace {

std::uint32_t idx(std::size_t i) { return static_cast<std::uint32_t>(i); }

RenderMesh box_mesh(const Eigen::Vector3f& h) {
  RenderMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                            (i & 4) ? h.z() : -h.z());
  // Two triangles per face, each face counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.push_back({idx(f[0]), idx(f[1]), idx(f[2])});
    m.triangles.push_back({idx(f[0]), idx(f[2]), idx(f[3])});
  }
  m.closed_outward = true;
  return m;
}

// A surface of revolution about z: rings of (radius, z), closed by the first and last
// rings' centres when their radius is non-zero. Used for cylinders, cones, spheres and
// capsules.
RenderMesh revolve(const std::vector<std::pair<float, float>>& rings, int slices) {
  RenderMesh m;
  const int n = slices;
  for (const auto& [r, z] : rings)
    for (int s = 0; s < n; ++s) {
      const double a = 2.0 * M_PI * s / n;
      m.vertices.emplace_back(static_cast<float>(r * std::cos(a)),
                              static_cast<float>(r * std::sin(a)), z);
    }
  for (std::size_t k = 0; k + 1 < rings.size(); ++k)
    for (int s = 0; s < n; ++s) {
      const std::size_t a = k * n + s, b = k * n + (s + 1) % n;
      const std::size_t c = (k + 1) * n + s, d = (k + 1) * n + (s + 1) % n;
      if (rings[k].first > 0.0f) m.triangles.push_back({idx(a), idx(b), idx(d)});
      if (rings[k + 1].first > 0.0f) m.triangles.push_back({idx(a), idx(d), idx(c)});
    }
  auto cap = [&](std::size_t ring) {
    if (rings[ring].first <= 0.0f) return;
    const std::size_t centre = m.vertices.size();
    m.vertices.emplace_back(0.0f, 0.0f, rings[ring].second);
    for (int s = 0; s < n; ++s)
      m.triangles.push_back({idx(centre), idx(ring * n + s), idx(ring * n + (s + 1) % n)});
  };
  cap(0);
  cap(rings.size() - 1);
  m.closed_outward = true;  // the rings run bottom to top, counter-clockwise about z
  return m;
}

// Rotation taking the z axis onto Bullet's up axis (0 = x, 1 = y, 2 = z).
Eigen::Isometry3d z_to_axis(int up) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (up == 0) T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).matrix();
  if (up == 1) T.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).matrix();
  return T;
}

RenderMesh along_axis(const RenderMesh& m, int up) {
  RenderMesh out;
  out.append(m, z_to_axis(up));
  out.closed_outward = m.closed_outward;  // a rotation keeps the winding
  return out;
}

RenderMesh sphere_rings(float radius, float half_height, int stacks, int slices) {
  // stacks per full sphere; a capsule splits them between its two hemispheres.
  std::vector<std::pair<float, float>> rings;
  const int half = std::max(1, stacks / 2);
  for (int k = 0; k <= half; ++k) {  // bottom hemisphere, pole first
    const double a = -M_PI / 2 + (M_PI / 2) * k / half;
    rings.emplace_back(static_cast<float>(radius * std::cos(a)),
                       static_cast<float>(radius * std::sin(a)) - half_height);
  }
  for (int k = (half_height > 0.0f ? 0 : 1); k <= half; ++k) {  // top hemisphere
    const double a = (M_PI / 2) * k / half;
    rings.emplace_back(static_cast<float>(radius * std::cos(a)),
                       static_cast<float>(radius * std::sin(a)) + half_height);
  }
  rings.front().first = 0.0f;
  rings.back().first = 0.0f;
  return revolve(rings, slices);
}

RenderMesh hull_of_points(const std::vector<btVector3>& pts) {
  RenderMesh m;
  if (pts.size() < 4) return m;
  btConvexHullComputer hull;
  hull.compute(&pts[0].x(), sizeof(btVector3), static_cast<int>(pts.size()), 0.0, 0.0);
  for (int i = 0; i < hull.vertices.size(); ++i)
    m.vertices.emplace_back(static_cast<float>(hull.vertices[i].x()),
                            static_cast<float>(hull.vertices[i].y()),
                            static_cast<float>(hull.vertices[i].z()));
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const int v0 = first->getSourceVertex();
    const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
    while (e->getTargetVertex() != v0) {
      m.triangles.push_back({idx(static_cast<std::size_t>(v0)),
                             idx(static_cast<std::size_t>(e->getSourceVertex())),
                             idx(static_cast<std::size_t>(e->getTargetVertex()))});
      e = e->getNextEdgeOfFace();
    }
  }
  m.closed_outward = true;  // btConvexHullComputer's faces run counter-clockwise outside
  return m;
}

struct TriangleCollector : btTriangleCallback {
  RenderMesh mesh;
  void processTriangle(btVector3* t, int, int) override {
    const auto base = mesh.vertices.size();
    for (int i = 0; i < 3; ++i)
      mesh.vertices.emplace_back(static_cast<float>(t[i].x()), static_cast<float>(t[i].y()),
                                 static_cast<float>(t[i].z()));
    mesh.triangles.push_back({idx(base), idx(base + 1), idx(base + 2)});
  }
};

// Mesh keys are unique in the process, so renderers may cache GPU buffers across caches.
std::atomic<std::uint64_t> g_next_mesh_key{1};

std::array<double, 8> fingerprint(const btCollisionShape& shape) {
  btVector3 lo, hi;
  btTransform id;
  id.setIdentity();
  shape.getAabb(id, lo, hi);
  double count = 0.0;
  if (shape.isCompound())
    count = static_cast<const btCompoundShape&>(shape).getNumChildShapes();
  else if (shape.getShapeType() == CONVEX_HULL_SHAPE_PROXYTYPE)
    count = static_cast<const btConvexHullShape&>(shape).getNumPoints();
  return {static_cast<double>(shape.getShapeType()),
          count,
          lo.x(),
          lo.y(),
          lo.z(),
          hi.x(),
          hi.y(),
          hi.z()};
}

}  // namespace

void RenderMesh::append(const RenderMesh& other, const Eigen::Isometry3d& T_this_other) {
  const auto base = vertices.size();
  const Eigen::Isometry3f T = T_this_other.cast<float>();
  for (const auto& v : other.vertices) vertices.push_back(T * v);
  for (const auto& t : other.triangles)
    triangles.push_back({idx(base + t[0]), idx(base + t[1]), idx(base + t[2])});
}

RenderMesh tessellate_shape(const btCollisionShape& shape, const TessellationOptions& o) {
  const int slices = std::max(3, o.round_slices);
  switch (shape.getShapeType()) {
    case BOX_SHAPE_PROXYTYPE: {
      const btVector3 h = static_cast<const btBoxShape&>(shape).getHalfExtentsWithMargin();
      return box_mesh(Eigen::Vector3f(static_cast<float>(h.x()), static_cast<float>(h.y()),
                                      static_cast<float>(h.z())));
    }
    case SPHERE_SHAPE_PROXYTYPE: {
      const auto r = static_cast<float>(static_cast<const btSphereShape&>(shape).getRadius());
      return sphere_rings(r, 0.0f, std::max(2, o.sphere_stacks), slices);
    }
    case CYLINDER_SHAPE_PROXYTYPE: {
      const auto& c = static_cast<const btCylinderShape&>(shape);
      const int up = c.getUpAxis();
      const btVector3 h = c.getHalfExtentsWithMargin();
      const auto r = static_cast<float>(c.getRadius());
      const auto hz = static_cast<float>(h[up]);
      return along_axis(revolve({{0.0f, -hz}, {r, -hz}, {r, hz}, {0.0f, hz}}, slices), up);
    }
    case CAPSULE_SHAPE_PROXYTYPE: {
      const auto& c = static_cast<const btCapsuleShape&>(shape);
      return along_axis(
          sphere_rings(static_cast<float>(c.getRadius()), static_cast<float>(c.getHalfHeight()),
                       std::max(2, o.sphere_stacks), slices),
          c.getUpAxis());
    }
    case CONE_SHAPE_PROXYTYPE: {
      const auto& c = static_cast<const btConeShape&>(shape);
      const auto r = static_cast<float>(c.getRadius());
      const auto hz = static_cast<float>(c.getHeight() / 2);
      return along_axis(revolve({{0.0f, -hz}, {r, -hz}, {0.0f, hz}}, slices), c.getConeUpIndex());
    }
    case CONVEX_HULL_SHAPE_PROXYTYPE: {
      const auto& h = static_cast<const btConvexHullShape&>(shape);
      std::vector<btVector3> pts;
      for (int i = 0; i < h.getNumPoints(); ++i) pts.push_back(h.getScaledPoint(i));
      return hull_of_points(pts);
    }
    case COMPOUND_SHAPE_PROXYTYPE: {
      const auto& c = static_cast<const btCompoundShape&>(shape);
      RenderMesh m;
      m.closed_outward = true;
      for (int i = 0; i < c.getNumChildShapes(); ++i) {
        const RenderMesh child = tessellate_shape(*c.getChildShape(i), o);
        m.closed_outward = m.closed_outward && child.closed_outward;
        m.append(child, to_eigen(c.getChildTransform(i)));
      }
      return m;
    }
    case STATIC_PLANE_PROXYTYPE: {
      const auto& p = static_cast<const btStaticPlaneShape&>(shape);
      const btVector3 n = p.getPlaneNormal();
      const Eigen::Vector3d nz(n.x(), n.y(), n.z());
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), nz).matrix();
      T.translation() = nz * p.getPlaneConstant();
      const auto e = static_cast<float>(o.plane_half_extent_m);
      RenderMesh quad;
      quad.vertices = {{-e, -e, 0}, {e, -e, 0}, {e, e, 0}, {-e, e, 0}};
      quad.triangles = {{0, 1, 2}, {0, 2, 3}};
      RenderMesh m;
      m.append(quad, T);
      return m;
    }
    default:
      break;
  }
  if (shape.isConvex()) {  // any other convex shape, from its support function
    btShapeHull sh(static_cast<const btConvexShape*>(&shape));
    sh.buildHull(0.0f);
    std::vector<btVector3> pts(sh.getVertexPointer(), sh.getVertexPointer() + sh.numVertices());
    return hull_of_points(pts);
  }
  if (shape.isConcave()) {
    TriangleCollector collector;
    const btVector3 big(1e30f, 1e30f, 1e30f);
    static_cast<const btConcaveShape&>(shape).processAllTriangles(&collector, -big, big);
    return collector.mesh;
  }
  throw InputError(std::string("depth rendering: unsupported Bullet collision shape '") +
                   shape.getName() + "'");
}

RenderMeshCache::RenderMeshCache(TessellationOptions options) : options_(options) {}

std::shared_ptr<const RenderMesh> RenderMeshCache::get(const btCollisionShape& shape,
                                                       std::uint64_t* key) {
  const auto fp = fingerprint(shape);
  auto it = entries_.find(&shape);
  if (it == entries_.end() || it->second.fingerprint != fp) {
    Entry e;
    e.fingerprint = fp;
    e.mesh = std::make_shared<const RenderMesh>(tessellate_shape(shape, options_));
    e.key = g_next_mesh_key.fetch_add(1);
    it = entries_.insert_or_assign(&shape, std::move(e)).first;
  }
  it->second.used = true;
  if (key) *key = it->second.key;
  return it->second.mesh;
}

void RenderMeshCache::prune_unused() {
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (!it->second.used) {
      it = entries_.erase(it);
    } else {
      it->second.used = false;
      ++it;
    }
  }
}

std::vector<RenderInstance> collect_render_scene(PhysicsWorld& world, RenderMeshCache& cache,
                                                 bool include_robot_links) {
  std::map<const btCollisionObject*, double> no_return;
  std::map<const btCollisionObject*, std::vector<double>> part_no_return;
  for (const SimObject& o : world.objects()) {
    if (o.no_return_fraction > 0.0) no_return[o.body] = o.no_return_fraction;
    if (!o.part_no_return_fraction.empty()) part_no_return[o.body] = o.part_no_return_fraction;
  }
  std::vector<RenderInstance> out;
  const btCollisionObjectArray& objs = world.dynamics().getCollisionObjectArray();
  out.reserve(static_cast<std::size_t>(objs.size()));
  for (int i = 0; i < objs.size(); ++i) {
    const btCollisionObject* body = objs[i];
    const btCollisionShape* shape = body->getCollisionShape();
    if (!shape) continue;
    if (!include_robot_links && btMultiBodyLinkCollider::upcast(body) != nullptr) continue;
    const Eigen::Isometry3d T_base_body = to_eigen(body->getWorldTransform());
    auto add = [&](const btCollisionShape& s, const Eigen::Isometry3d& T_base_mesh,
                   double no_return_fraction) {
      RenderInstance inst;
      inst.mesh = cache.get(s, &inst.mesh_key);
      if (inst.mesh->triangles.empty()) return;
      inst.T_base_mesh = T_base_mesh;
      inst.no_return_level = no_return_level(no_return_fraction);
      inst.body = body;
      out.push_back(std::move(inst));
    };
    const auto parts = part_no_return.find(body);
    if (parts != part_no_return.end() && shape->isCompound()) {
      // The parts return depth differently: one instance per part.
      const auto& c = static_cast<const btCompoundShape&>(*shape);
      for (int k = 0; k < c.getNumChildShapes(); ++k) {
        const auto part = static_cast<std::size_t>(k);
        add(*c.getChildShape(k), T_base_body * to_eigen(c.getChildTransform(k)),
            part < parts->second.size() ? parts->second[part] : 0.0);
      }
    } else {
      const auto it = no_return.find(body);
      add(*shape, T_base_body, it != no_return.end() ? it->second : 0.0);
    }
  }
  cache.prune_unused();
  return out;
}

std::uint8_t no_return_level(double fraction) {
  if (!(fraction > 0.0)) return 0;
  if (fraction >= 1.0) return kNoReturnAll;
  const double level = std::clamp(std::round(fraction * kNoReturnAll), 1.0, kNoReturnAll - 1.0);
  return static_cast<std::uint8_t>(level);
}

std::size_t triangle_count(const std::vector<RenderInstance>& scene) {
  std::size_t n = 0;
  for (const auto& i : scene) n += i.mesh->triangle_count();
  return n;
}

}  // namespace ggtwin::sim
