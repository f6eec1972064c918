#include "attempt_replay.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include "ggtwin/sim/bullet_conversions.h"
#include "ggtwin/sim/evidence_meshes.h"

namespace ggtwin::sim {
namespace {

using Json = nlohmann::json;

// 0.01 mm and 1e-5 in a quaternion: far below what a viewer shows, and compact.
// Doubles, not floats: JSON writes a double's shortest form ("0.45312"), a float's
// widened value in 17 digits.
double rounded(double v, double step) {
  return std::isfinite(v) ? std::round(v / step) * step : 0.0;
}

void append_pose(std::vector<double>& out, const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation();
  const Eigen::Quaterniond q(T.linear());
  for (int i = 0; i < 3; ++i) out.push_back(rounded(p[i], 1e-5));
  for (const double c : {q.x(), q.y(), q.z(), q.w()}) out.push_back(rounded(c, 1e-5));
}

Json mesh_json(const RenderMesh& m) {
  Json v = Json::array(), f = Json::array();
  for (const Eigen::Vector3f& p : m.vertices)
    for (int i = 0; i < 3; ++i) v.push_back(rounded(p[i], 1e-5));
  for (const auto& t : m.triangles)
    for (const std::uint32_t i : t) f.push_back(i);
  return {{"v", std::move(v)}, {"f", std::move(f)}};
}

}  // namespace

AttemptReplay::AttemptReplay(const PhysicsWorld& world, const FingerBodies& fingers) {
  RenderMeshCache cache;
  // collect_render_scene only reads the world (its cache is this constructor's own).
  const std::vector<RenderInstance> scene =
      collect_render_scene(const_cast<PhysicsWorld&>(world), cache, true);
  std::map<std::uint64_t, std::size_t> mesh_index;
  std::map<int, std::string> object_names;
  for (const SimObject& o : world.objects()) object_names[o.id] = o.name;
  int robot_parts = 0;
  for (const RenderInstance& inst : scene) {
    if (inst.body == nullptr || !inst.mesh) continue;
    auto [it, added] = mesh_index.emplace(inst.mesh_key, meshes_.size());
    if (added) meshes_.push_back(inst.mesh);
    const auto in = [&](const std::vector<const btCollisionObject*>& v) {
      return std::find(v.begin(), v.end(), inst.body) != v.end();
    };
    const int id = world.object_id_of(inst.body);
    std::string kind = "robot", name;
    if (inst.body == world.table_body()) {
      kind = name = "table";
    } else if (id >= 0) {
      kind = "object";
      name = object_names[id];
    } else if (in(fingers.left)) {
      kind = name = "finger_left";
    } else if (in(fingers.right)) {
      kind = name = "finger_right";
    } else {
      name = "robot_" + std::to_string(robot_parts++);
    }
    bodies_json_.push_back({{"name", name}, {"kind", kind}});
    const Eigen::Isometry3d T_base_body = to_eigen(inst.body->getWorldTransform());
    bodies_.push_back({inst.body, T_base_body.inverse() * inst.T_base_mesh, it->second});
  }
}

void AttemptReplay::sample(const Eigen::Isometry3d& T_base_camera) {
  std::vector<double> row;
  row.reserve(bodies_.size() * 7);
  for (const Body& b : bodies_)
    append_pose(row, to_eigen(b.body->getWorldTransform()) * b.T_body_mesh);
  poses_.push_back(std::move(row));
  std::vector<double> cam;
  append_pose(cam, T_base_camera);
  camera_.push_back(std::move(cam));
}

std::vector<AttemptReplay::MeshFile> AttemptReplay::mesh_files() const {
  std::vector<MeshFile> out;
  for (const auto& mesh : meshes_) {
    std::string text = mesh_json(*mesh).dump();
    std::string hash = mesh_content_hash(text);
    out.push_back({std::move(hash), std::move(text)});
  }
  return out;
}

Json AttemptReplay::to_json(const std::vector<MeshFile>& meshes) const {
  Json names = Json::object();
  for (const MeshFile& m : meshes) names[m.hash] = mesh_file_name(m.hash);
  Json bodies = bodies_json_;
  for (std::size_t i = 0; i < bodies_.size(); ++i) bodies[i]["mesh"] = meshes[bodies_[i].mesh].hash;
  return {{"bodies", std::move(bodies)},
          {"meshes", std::move(names)},
          {"poses", poses_},
          {"camera", camera_},
          {"frames", frames_.to_json()}};
}

}  // namespace ggtwin::sim
