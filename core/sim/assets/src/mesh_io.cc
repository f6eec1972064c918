#include "ggtwin/sim/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "ggtwin/error.h"

namespace ggtwin::sim {
namespace {

[[noreturn]] void fail_at(const std::filesystem::path& file, int line, const std::string& what) {
  throw InputError(file.string() + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what);
}

std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail_at(file, 0, "cannot open mesh file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool parse_double(const std::string& token, double& out) {
  char* end = nullptr;
  out = std::strtod(token.c_str(), &end);
  return !token.empty() && end != nullptr && *end == '\0';
}

// Collects each group's used vertices (sorted, unique) once all faces are read.
void finish_groups(TriangleMesh& mesh, const std::vector<std::set<int>>& used) {
  for (const auto& g : used) {
    if (!g.empty()) mesh.groups.emplace_back(g.begin(), g.end());
  }
}

}  // namespace

TriangleMesh read_obj(const std::filesystem::path& file) {
  const std::string text = read_all(file);
  std::istringstream in(text);
  TriangleMesh mesh;
  std::vector<std::set<int>> used(1);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string tag;
    if (!(ls >> tag) || tag[0] == '#') continue;
    if (tag == "v") {
      Eigen::Vector3d v;
      for (int k = 0; k < 3; ++k) {
        std::string t;
        if (!(ls >> t) || !parse_double(t, v[k]))
          fail_at(file, line_no, "malformed vertex (expected 'v x y z')");
      }
      mesh.vertices.push_back(v);
    } else if (tag == "f") {
      std::vector<int> idx;
      std::string t;
      while (ls >> t) {
        const std::string first = t.substr(0, t.find('/'));
        char* end = nullptr;
        const long i = std::strtol(first.c_str(), &end, 10);
        if (first.empty() || *end != '\0' || i == 0)
          fail_at(file, line_no, "malformed face index '" + t + "'");
        const long n = static_cast<long>(mesh.vertices.size());
        const long zero_based = i > 0 ? i - 1 : n + i;
        if (zero_based < 0 || zero_based >= n)
          fail_at(file, line_no, "face index " + std::to_string(i) + " out of range");
        idx.push_back(static_cast<int>(zero_based));
      }
      if (idx.size() < 3) fail_at(file, line_no, "face with fewer than 3 vertices");
      for (std::size_t k = 1; k + 1 < idx.size(); ++k)
        mesh.triangles.push_back({idx[0], idx[k], idx[k + 1]});
      used.back().insert(idx.begin(), idx.end());
    } else if (tag == "o" || tag == "g") {
      if (!used.back().empty()) used.emplace_back();
    }
  }
  if (mesh.vertices.empty()) fail_at(file, 0, "OBJ file has no vertices");
  finish_groups(mesh, used);
  if (mesh.groups.empty()) {  // a point cloud: one group of every vertex
    mesh.groups.emplace_back(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
      mesh.groups.back()[i] = static_cast<int>(i);
  }
  return mesh;
}

TriangleMesh read_stl(const std::filesystem::path& file) {
  const std::string data = read_all(file);
  TriangleMesh mesh;
  auto add_triangle = [&mesh](const std::array<Eigen::Vector3d, 3>& t) {
    const int base = static_cast<int>(mesh.vertices.size());
    for (const auto& v : t) mesh.vertices.push_back(v);
    mesh.triangles.push_back({base, base + 1, base + 2});
  };
  std::uint32_t count = 0;
  if (data.size() >= 84) std::memcpy(&count, data.data() + 80, sizeof count);
  const bool binary = data.size() >= 84 && data.size() == 84 + 50ull * count;
  if (binary) {
    for (std::uint32_t i = 0; i < count; ++i) {
      const char* rec = data.data() + 84 + 50ull * i + 12;  // skip the normal
      std::array<Eigen::Vector3d, 3> t;
      for (int v = 0; v < 3; ++v) {
        float xyz[3];
        std::memcpy(xyz, rec + 12 * v, sizeof xyz);
        t[static_cast<std::size_t>(v)] = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
      }
      add_triangle(t);
    }
  } else {
    if (data.compare(0, 5, "solid") != 0)
      fail_at(file, 0, "neither a binary STL (size does not match its count) nor ASCII STL");
    std::istringstream in(data);
    std::string line;
    int line_no = 0;
    std::array<Eigen::Vector3d, 3> t;
    int k = 0;
    while (std::getline(in, line)) {
      ++line_no;
      std::istringstream ls(line);
      std::string tag;
      if (!(ls >> tag) || tag != "vertex") continue;
      Eigen::Vector3d v;
      for (int c = 0; c < 3; ++c) {
        std::string tok;
        if (!(ls >> tok) || !parse_double(tok, v[c]))
          fail_at(file, line_no, "malformed vertex (expected 'vertex x y z')");
      }
      t[static_cast<std::size_t>(k++)] = v;
      if (k == 3) {
        add_triangle(t);
        k = 0;
      }
    }
  }
  if (mesh.triangles.empty()) fail_at(file, 0, "STL file has no triangles");
  mesh.groups.emplace_back(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    mesh.groups.back()[i] = static_cast<int>(i);
  return mesh;
}

TriangleMesh read_mesh(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!std::filesystem::exists(file)) fail_at(file, 0, "mesh file not found");
  if (ext == ".obj") return read_obj(file);
  if (ext == ".stl") return read_stl(file);
  fail_at(file, 0, "unknown mesh format '" + ext + "' (expected .obj or .stl)");
}

}  // namespace ggtwin::sim
