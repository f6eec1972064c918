#include "attempt_replay.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>

#include "ggtwin/sim/bullet_conversions.h"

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

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t b0 = bytes[i];
    const std::uint32_t b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0;
    const std::uint32_t b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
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
  std::vector<double> row;
  row.reserve(bodies_.size() * 7);
  for (const Body& b : bodies_)
    append_pose(row, to_eigen(b.body->getWorldTransform()) * b.T_body_mesh);
  poses_.push_back(std::move(row));
  std::vector<double> cam;
  append_pose(cam, T_base_camera);
  camera_.push_back(std::move(cam));
}

void AttemptReplay::frame(double t_s, const DepthFrame& frame, const Detection* detection) {
  const DepthImage& d = frame.image;
  if (d.empty()) return;
  // Only the pixels kept are read: this runs on every frame of every attempt, kept or not.
  const int step = std::max(1, (d.width + 159) / 160);
  Frame f;
  f.t_s = t_s;
  f.width = d.width / step;
  f.height = d.height / step;
  std::vector<float> z(static_cast<std::size_t>(f.width) * f.height);
  float near_m = std::numeric_limits<float>::infinity(), far_m = 0.0f;
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c) {
      const float v = d.at(r * step, c * step);
      z[static_cast<std::size_t>(r) * f.width + c] = v;
      if (DepthImage::valid(v)) {
        near_m = std::min(near_m, v);
        far_m = std::max(far_m, v);
      }
    }
  if (!(far_m > 0.0f)) return;
  f.near_m = near_m;
  f.far_m = far_m;
  const float span = std::max(far_m - near_m, 1e-3f);
  f.depth8.resize(z.size(), 0);
  for (std::size_t i = 0; i < z.size(); ++i)
    if (DepthImage::valid(z[i]))
      f.depth8[i] = static_cast<std::uint8_t>(1 + std::lround(254.0f * (z[i] - near_m) / span));
  if (detection != nullptr && !detection->image_grasps.empty()) {
    const ImageGrasp& g = detection->image_grasps.front();
    f.grasp = {g.u_px / step, g.v_px / step, g.angle_rad, g.width_px / step};
  }
  frames_.push_back(std::move(f));
}

Json AttemptReplay::to_json() const {
  Json meshes = Json::object();  // built only for the attempts whose evidence is kept
  for (const auto& [id, mesh] : meshes_) meshes[id] = mesh_json(*mesh);
  Json frames = Json::array();
  for (const Frame& f : frames_) {
    Json grasp = nullptr;
    if (f.grasp)
      grasp = {rounded((*f.grasp)[0], 0.01), rounded((*f.grasp)[1], 0.01),
               rounded((*f.grasp)[2], 1e-4), rounded((*f.grasp)[3], 0.01)};
    frames.push_back({{"t_s", rounded(f.t_s, 1e-6)},
                      {"width", f.width},
                      {"height", f.height},
                      {"near_m", rounded(f.near_m, 1e-5)},
                      {"far_m", rounded(f.far_m, 1e-5)},
                      {"depth8", base64(f.depth8)},
                      {"grasp", std::move(grasp)}});
  }
  return {{"bodies", bodies_json_},
          {"meshes", std::move(meshes)},
          {"poses", poses_},
          {"camera", camera_},
          {"frames", std::move(frames)}};
}

}  // namespace ggtwin::sim
