#include "ggtwin/sim/mesh_hacd.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <tuple>
#include <vector>

// HACD's headers are not warning-clean (old-style casts, shadowing, unused parameters);
// they come through the SYSTEM include dir of Bullet, and the pragmas keep it so.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#include <HACD/hacdHACD.h>
#pragma GCC diagnostic pop

#include "ggtwin/error.h"

namespace ggtwin::sim {
namespace {

// HACD normalises its input to a 1000-unit box; we hand it the mesh already in that
// frame so that `concavity` converts exactly (concavity * kBox / extent).
constexpr double kBox = 1000.0;

struct Soup {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// Merges the vertices that fall into one cell of a grid (cell size `cell`, origin `lo`)
// into their mean, and drops the triangles that collapse or repeat. Cells and
// triangles are kept in a deterministic (sorted / first-seen) order.
Soup cluster_vertices(const TriangleMesh& mesh, const Eigen::Vector3d& lo, double cell) {
  using Key = std::tuple<long long, long long, long long>;
  std::map<Key, int> cell_index;
  std::vector<int> remap(mesh.vertices.size(), -1);
  std::vector<Eigen::Vector3d> sum;
  std::vector<int> count;
  for (const auto& t : mesh.triangles) {
    for (int i : t) {
      const auto u = static_cast<std::size_t>(i);
      if (remap[u] >= 0) continue;
      const Eigen::Vector3d q = (mesh.vertices[u] - lo) / cell;
      const Key key{std::llround(q.x()), std::llround(q.y()), std::llround(q.z())};
      const auto [it, fresh] = cell_index.emplace(key, static_cast<int>(sum.size()));
      if (fresh) {
        sum.emplace_back(Eigen::Vector3d::Zero());
        count.push_back(0);
      }
      remap[u] = it->second;
      sum[static_cast<std::size_t>(it->second)] += mesh.vertices[u];
      ++count[static_cast<std::size_t>(it->second)];
    }
  }
  Soup out;
  out.vertices.resize(sum.size());
  for (std::size_t i = 0; i < sum.size(); ++i) out.vertices[i] = sum[i] / count[i];
  std::set<std::array<int, 3>> seen;
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> r = {remap[static_cast<std::size_t>(t[0])],
                                  remap[static_cast<std::size_t>(t[1])],
                                  remap[static_cast<std::size_t>(t[2])]};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    std::array<int, 3> key = r;
    std::sort(key.begin(), key.end());
    if (seen.insert(key).second) out.triangles.push_back(r);
  }
  return out;
}

// One HACD run on the normalised soup; returns the number of clusters (0 on failure).
std::size_t run_hacd(HACD::HACD& hacd, std::vector<HACD::Vec3<HACD::Real>>& points,
                     std::vector<HACD::Vec3<long>>& triangles, std::size_t min_clusters,
                     double concavity, std::size_t max_vertices) {
  hacd.SetPoints(points.data());
  hacd.SetNPoints(points.size());
  hacd.SetTriangles(triangles.data());
  hacd.SetNTriangles(triangles.size());
  // Bullet's ConvexDecompositionDemo settings: a little compactness, no volume term,
  // no extra distance points (they cost time and rarely change the hulls here).
  hacd.SetCompacityWeight(0.1);
  hacd.SetVolumeWeight(0.0);
  hacd.SetNClusters(min_clusters);
  hacd.SetNVerticesPerCH(max_vertices);
  hacd.SetConcavity(concavity);
  // Extra distance points on faces let HACD see concavity inside large flat faces
  // (voxel-like or CAD meshes), not only at vertices.
  hacd.SetAddExtraDistPoints(true);
  hacd.SetAddNeighboursDistPoints(false);
  hacd.SetAddFacesPoints(true);
  if (!hacd.Compute()) return 0;
  return hacd.GetNClusters();
}

}  // namespace

// True when the points span no volume (all within 1e-6 of the box size of a plane).
static bool is_flat(const std::vector<HACD::Vec3<HACD::Real>>& p) {
  if (p.size() < 4) return true;
  const Eigen::Vector3d a(p[0].X(), p[0].Y(), p[0].Z());
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (std::size_t i = 1; i < p.size() && normal.norm() < 1e-9; ++i)
    for (std::size_t j = i + 1; j < p.size() && normal.norm() < 1e-9; ++j)
      normal = (Eigen::Vector3d(p[i].X(), p[i].Y(), p[i].Z()) - a)
                   .cross(Eigen::Vector3d(p[j].X(), p[j].Y(), p[j].Z()) - a);
  if (normal.norm() < 1e-9) return true;
  normal.normalize();
  for (const auto& q : p)
    if (std::abs(normal.dot(Eigen::Vector3d(q.X(), q.Y(), q.Z()) - a)) > 1e-3) return false;
  return true;  // in HACD's 1000-unit box, 1e-3 is 1e-6 of the object's size
}

TriangleMesh hacd_decompose(const TriangleMesh& mesh, const HacdOptions& options,
                            const std::string& where) {
  if (mesh.triangles.empty())
    throw InputError(where + ": decomposition 'hacd' needs a mesh with triangles");
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const auto& t : mesh.triangles) {
    for (int i : t) {
      lo = lo.cwiseMin(mesh.vertices[static_cast<std::size_t>(i)]);
      hi = hi.cwiseMax(mesh.vertices[static_cast<std::size_t>(i)]);
    }
  }
  const double extent = (hi - lo).maxCoeff();
  if (!(extent > 0.0) || !std::isfinite(extent))
    throw InputError(where + ": decomposition 'hacd' needs a mesh with a non-zero size");
  // Weld coincident vertices (many OBJ/STL files repeat them per face), then coarsen
  // the grid by 1.25x a step until the triangle cap holds.
  Soup soup = cluster_vertices(mesh, lo, extent * 1e-6);
  for (double cell = extent / 256.0; soup.triangles.size() > options.max_triangles; cell *= 1.25)
    soup = cluster_vertices(mesh, lo, cell);
  if (soup.triangles.empty())
    throw InputError(where + ": decomposition 'hacd': every triangle is degenerate");
  const double k = kBox / extent;
  std::vector<HACD::Vec3<HACD::Real>> points;
  points.reserve(soup.vertices.size());
  for (const auto& v : soup.vertices) {
    const Eigen::Vector3d q = (v - lo) * k;
    points.emplace_back(q.x(), q.y(), q.z());
  }
  std::vector<HACD::Vec3<long>> triangles;
  triangles.reserve(soup.triangles.size());
  for (const auto& t : soup.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  // HACD moves the points it is given (normalise/denormalise): run on copies.
  const auto max_hulls = static_cast<std::size_t>(std::max(1, options.max_hulls));
  auto pts = points;
  auto tris = triangles;
  auto hacd = std::make_unique<HACD::HACD>();
  std::size_t n =
      run_hacd(*hacd, pts, tris, 1, options.concavity * k, options.max_vertices_per_hull);
  if (n > max_hulls) {  // too concave for max_hulls: merge the cheapest down to the cap
    pts = points;
    tris = triangles;
    hacd = std::make_unique<HACD::HACD>();
    n = run_hacd(*hacd, pts, tris, max_hulls, 1e30, options.max_vertices_per_hull);
  }
  if (n == 0) throw InputError(where + ": HACD found no convex decomposition");
  TriangleMesh out;
  for (std::size_t c = 0; c < n; ++c) {
    const std::size_t np = hacd->GetNPointsCH(c), nt = hacd->GetNTrianglesCH(c);
    if (np < 4) continue;
    std::vector<HACD::Vec3<HACD::Real>> hp(np);
    std::vector<HACD::Vec3<long>> ht(nt);
    if (!hacd->GetCH(c, hp.data(), ht.data())) continue;
    if (is_flat(hp)) continue;  // HACD can leave a cluster that is a single flat patch
    const int base = static_cast<int>(out.vertices.size());
    std::vector<int>& group = out.groups.emplace_back();
    for (std::size_t i = 0; i < np; ++i) {
      out.vertices.push_back(lo + Eigen::Vector3d(hp[i].X(), hp[i].Y(), hp[i].Z()) / k);
      group.push_back(base + static_cast<int>(i));
    }
    for (const auto& t : ht) {
      out.triangles.push_back({base + static_cast<int>(t.X()), base + static_cast<int>(t.Y()),
                               base + static_cast<int>(t.Z())});
    }
  }
  if (out.groups.empty()) throw InputError(where + ": HACD found no convex decomposition");
  return out;
}

}  // namespace ggtwin::sim
