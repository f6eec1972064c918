// Approximate convex decomposition of a triangle mesh with Bullet's HACD library
// (Khaled Mamou's Hierarchical Approximate Convex Decomposition, Debian's
// libbullet-extras-dev). Used for meshes whose manifest says `decomposition: hacd`.
#pragma once

#include <cstddef>
#include <string>

#include "ggtwin/sim/mesh_io.h"

namespace ggtwin::sim {

struct HacdOptions {
  // At most this many convex hulls; HACD stops merging at `concavity` first, and a
  // second pass merges down to max_hulls when the first one left more.
  int max_hulls = 16;
  // Largest allowed concavity (distance of the surface below a hull), in the mesh's
  // own units (metres for the meshes this project reads).
  double concavity = 0.01;
  // HACD's cost grows much faster than linearly with the triangle count (thousands of
  // triangles take seconds), so a bigger input is first decimated by vertex clustering
  // on a grid, coarsened until at most this many triangles remain (800: a Dex-Net part
  // in well under a second, still 15-16 hulls).
  std::size_t max_triangles = 800;
  // Largest number of vertices HACD keeps per hull.
  std::size_t max_vertices_per_hull = 64;
};

// The hulls as a mesh: one group per hull (its vertices), with each hull's triangles.
// Deterministic: the same mesh and options give the same hulls, in the same order.
// A mesh without triangles, or one HACD cannot decompose, is an InputError naming `where`.
TriangleMesh hacd_decompose(const TriangleMesh& mesh, const HacdOptions& options,
                            const std::string& where);

}  // namespace ggtwin::sim
