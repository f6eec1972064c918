// Small readers for the triangle meshes objects are made of: Wavefront OBJ (vertices,
// faces, 'o'/'g' groups) and STL (binary or ASCII). Units are whatever the file holds
// (metres for every mesh this project reads); no materials, normals or textures.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace ggtwin::sim {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // indices into vertices (fans split)
  // Vertex indices used by the faces of each OBJ object/group, in file order (one group
  // for STL and for an OBJ without 'o'/'g' lines). A VHACD output has one per hull.
  std::vector<std::vector<int>> groups;
};

// Reads an OBJ or STL file by its extension (case-insensitive). A missing or unreadable
// file, an unknown extension, or a malformed line is an InputError naming the file (and
// line, for OBJ/ASCII STL).
TriangleMesh read_mesh(const std::filesystem::path& file);
TriangleMesh read_obj(const std::filesystem::path& file);
TriangleMesh read_stl(const std::filesystem::path& file);

}  // namespace ggtwin::sim
