#include "attempt_replay.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "ggtwin/sim/bullet_conversions.h"

namespace ggtwin::sim {
namespace {

using Json = nlohmann::json;

// 0.01 mm and 1e-5 in a quaternion: far below what a viewer shows, and compact.
float rounded(double v, double step) {
  return std::isfinite(v) ? static_cast<float>(std::round(v / step) * step) : 0.0f;
}

void append_pose(std::vector<float>& out, const Eigen::Isometry3d& T) {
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
  std::map<std::uint64_t, std::string> mesh_ids;
  std::map<int, std::string> object_names;
  for (const SimObject& o : world.objects()) object_names[o.id] = o.name;
  int robot_parts = 0;
  for (const RenderInstance& inst : scene) {
    if (inst.body == nullptr || !inst.mesh) continue;
    auto [it, added] = mesh_ids.emplace(inst.mesh_key, "m" + std::to_string(mesh_ids.size()));
    if (added) meshes_.emplace_back(it->second, inst.mesh);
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
    bodies_json_.push_back({{"name", name}, {"kind", kind}, {"mesh", it->second}});
    const Eigen::Isometry3d T_base_body = to_eigen(inst.body->getWorldTransform());
    bodies_.push_back({inst.body, T_base_body.inverse() * inst.T_base_mesh});
  }
}

void AttemptReplay::sample(const Eigen::Isometry3d& T_base_camera) {
  std::vector<float> row;
  row.reserve(bodies_.size() * 7);
  for (const Body& b : bodies_)
    append_pose(row, to_eigen(b.body->getWorldTransform()) * b.T_body_mesh);
  poses_.push_back(std::move(row));
  std::vector<float> cam;
  append_pose(cam, T_base_camera);
  camera_.push_back(std::move(cam));
}

Json AttemptReplay::to_json() const {
  Json meshes = Json::object();  // built only for the attempts whose evidence is kept
  for (const auto& [id, mesh] : meshes_) meshes[id] = mesh_json(*mesh);
  return {{"bodies", bodies_json_},
          {"meshes", std::move(meshes)},
          {"poses", poses_},
          {"camera", camera_}};
}

}  // namespace ggtwin::sim
