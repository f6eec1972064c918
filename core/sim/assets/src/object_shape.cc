#include "ggtwin/sim/object_shape.h"

#include <LinearMath/btConvexHullComputer.h>

#include <cmath>

#include "ggtwin/error.h"
#include "ggtwin/sim/bullet_conversions.h"
#include "ggtwin/sim/mesh_hacd.h"
#include "ggtwin/sim/mesh_io.h"

namespace ggtwin::sim {
namespace {

btScalar s(double v) { return static_cast<btScalar>(v); }

struct Hull {
  std::unique_ptr<btConvexHullShape> shape;  // vertices relative to `centroid`
  double volume_m3 = 0.0;
  btVector3 centroid{0, 0, 0};  // volume centroid in the part frame
};

// The convex hull of `points` (already scaled): only hull vertices are kept, and its
// volume is summed from the hull's faces.
Hull make_hull(const std::vector<btVector3>& points, const std::string& where) {
  btConvexHullComputer hc;
  if (points.size() < 4) throw InputError(where + ": a convex part needs at least 4 points");
  hc.compute(&points[0].x(), sizeof(btVector3), static_cast<int>(points.size()), 0, 0);
  if (hc.vertices.size() < 4 || hc.faces.size() < 4)
    throw InputError(where + ": degenerate convex hull (points are flat or coincide)");
  double volume = 0.0;
  btVector3 moment(0, 0, 0);  // sum of tetrahedron volume * centroid (apex at origin)
  for (int f = 0; f < hc.faces.size(); ++f) {
    const btConvexHullComputer::Edge* e0 = &hc.edges[hc.faces[f]];
    const btVector3& a = hc.vertices[e0->getSourceVertex()];
    const btConvexHullComputer::Edge* e = e0->getNextEdgeOfFace();
    btVector3 b = hc.vertices[e->getSourceVertex()];
    for (e = e->getNextEdgeOfFace(); e != e0; e = e->getNextEdgeOfFace()) {
      const btVector3& c = hc.vertices[e->getSourceVertex()];
      const double v = static_cast<double>(a.dot(b.cross(c))) / 6.0;
      volume += v;
      moment += (a + b + c) * s(v / 4.0);
      b = c;
    }
  }
  Hull h;
  if (std::abs(volume) > 1e-12) h.centroid = moment / s(volume);
  for (int i = 0; i < hc.vertices.size(); ++i) hc.vertices[i] -= h.centroid;
  h.shape = std::make_unique<btConvexHullShape>(&hc.vertices[0].x(), hc.vertices.size(),
                                                static_cast<int>(sizeof(btVector3)));
  h.shape->setMargin(s(kObjectMargin_m));
  if (hc.vertices.size() <= 64) h.shape->initializePolyhedralFeatures();
  h.volume_m3 = std::abs(volume);
  return h;
}

}  // namespace

std::unique_ptr<ObjectShape> build_object_shape(const ObjectSpec& spec) {
  auto out = std::make_unique<ObjectShape>();
  const std::string where = spec.source.empty() ? spec.name : spec.source + " (" + spec.name + ")";
  const double k = spec.scale;
  struct Child {
    btCollisionShape* shape;
    btTransform T;
    double volume_m3;
  };
  std::vector<Child> children;
  double part_no_return = spec.no_return_fraction;
  auto add = [&](std::unique_ptr<btCollisionShape> shape, const Eigen::Isometry3d& T_part,
                 double volume, const btVector3& centroid = btVector3(0, 0, 0)) {
    Eigen::Isometry3d T = T_part;
    T.translation() *= k;
    children.push_back(
        {shape.get(), to_bt(T) * btTransform(btQuaternion::getIdentity(), centroid), volume});
    out->children.push_back(std::move(shape));
    out->child_no_return_fraction.push_back(part_no_return);
  };
  for (const ShapePart& p : spec.parts) {
    part_no_return = p.no_return_fraction.value_or(spec.no_return_fraction);
    switch (p.kind) {
      case ShapePart::Kind::box: {
        const Eigen::Vector3d h = 0.5 * k * p.size_m;
        auto b = std::make_unique<btBoxShape>(btVector3(s(h.x()), s(h.y()), s(h.z())));
        b->setMargin(s(std::min(kObjectMargin_m, 0.5 * h.minCoeff())));
        b->initializePolyhedralFeatures();
        add(std::move(b), p.T_object_part, 8.0 * h.x() * h.y() * h.z());
        break;
      }
      case ShapePart::Kind::sphere: {
        const double r = k * p.radius_m;
        add(std::make_unique<btSphereShape>(s(r)), p.T_object_part, 4.0 / 3.0 * M_PI * r * r * r);
        break;
      }
      case ShapePart::Kind::cylinder: {
        const double r = k * p.radius_m, hh = 0.5 * k * p.height_m;
        auto c = std::make_unique<btCylinderShapeZ>(btVector3(s(r), s(r), s(hh)));
        c->setMargin(s(std::min(kObjectMargin_m, 0.5 * std::min(r, hh))));
        add(std::move(c), p.T_object_part, M_PI * r * r * 2.0 * hh);
        break;
      }
      case ShapePart::Kind::capsule: {
        const double r = k * p.radius_m, h = k * p.height_m;
        add(std::make_unique<btCapsuleShapeZ>(s(r), s(h)), p.T_object_part,
            M_PI * r * r * h + 4.0 / 3.0 * M_PI * r * r * r);
        break;
      }
      case ShapePart::Kind::hull: {
        std::vector<btVector3> pts;
        for (const auto& v : p.points_m) pts.emplace_back(s(k * v.x()), s(k * v.y()), s(k * v.z()));
        Hull h = make_hull(pts, where);
        add(std::move(h.shape), p.T_object_part, h.volume_m3, h.centroid);
        break;
      }
      case ShapePart::Kind::mesh: {
        TriangleMesh mesh = read_mesh(p.mesh_file);
        if (p.decomposition == "hacd") {  // its hulls become groups, built like `given`
          HacdOptions o;
          o.max_hulls = p.max_hulls;
          o.concavity = p.concavity_m / k;  // in the file's units
          mesh = hacd_decompose(mesh, o, p.mesh_file.string());
        }
        std::vector<std::vector<int>> groups = mesh.groups;
        if (p.decomposition == "hull") {
          groups.assign(1, {});
          for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
            groups[0].push_back(static_cast<int>(i));
        }
        for (const auto& g : groups) {
          std::vector<btVector3> pts;
          for (int i : g) {
            const Eigen::Vector3d& v = mesh.vertices[static_cast<std::size_t>(i)];
            pts.emplace_back(s(k * v.x()), s(k * v.y()), s(k * v.z()));
          }
          if (pts.size() < 4) continue;  // stray line/point groups of a decomposition
          Hull h = make_hull(pts, p.mesh_file.string());
          add(std::move(h.shape), p.T_object_part, h.volume_m3, h.centroid);
        }
        break;
      }
    }
  }
  if (children.empty()) throw InputError(where + ": object has no convex parts");
  // Masses by volume; a degenerate total (all thin) falls back to equal shares.
  double total = 0.0;
  for (const auto& c : children) total += c.volume_m3;
  btCompoundShape tmp(false, static_cast<int>(children.size()));
  btAlignedObjectArray<btScalar> masses;
  for (const auto& c : children) {
    tmp.addChildShape(c.T, c.shape);
    const double share =
        total > 0.0 ? c.volume_m3 / total : 1.0 / static_cast<double>(children.size());
    // A static body (mass 0) still needs a frame at its parts' centre: unit mass places it.
    masses.push_back(s((spec.mass_kg > 0.0 ? spec.mass_kg : 1.0) * share));
  }
  btTransform principal;
  btVector3 inertia;
  tmp.calculatePrincipalAxisTransform(&masses[0], principal, inertia);
  out->T_object_com = principal;
  out->inertia_kgm2 = spec.mass_kg > 0.0 ? inertia : btVector3(0, 0, 0);
  out->compound = std::make_unique<btCompoundShape>(true, static_cast<int>(children.size()));
  const btTransform com_object = principal.inverse();
  for (const auto& c : children) out->compound->addChildShape(com_object * c.T, c.shape);
  out->compound->setMargin(s(kObjectMargin_m));
  btVector3 center;
  btScalar radius = 0;
  tmp.getBoundingSphere(center, radius);
  out->bounding_radius_m = static_cast<double>(center.length() + radius);
  return out;
}

}  // namespace ggtwin::sim
