// The scene of one attempt for the 3-D replay that `ggtwin report` writes: every
// collision body's mesh (table, objects, arm links, fingers) once, in its own frame,
// and its pose at every control cycle, with the wrist camera's pose. Kept in the
// attempt's evidence file beside the cycle-by-cycle contacts. Read-only on the world.
#pragma once

#include <btBulletCollisionCommon.h>

#include <Eigen/Geometry>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "ggtwin/sim/physics_world.h"
#include "ggtwin/sim/render_mesh.h"

namespace ggtwin::sim {

class AttemptReplay {
 public:
  AttemptReplay(const PhysicsWorld& world, const FingerBodies& fingers);
  // After each control cycle, with the camera's pose then.
  void sample(const Eigen::Isometry3d& T_base_camera);
  // {"bodies": [{"name", "kind": table|object|finger_left|finger_right|robot, "mesh"}],
  //  "meshes": {"m0": {"v": [x, y, z, ...], "f": [i, j, k, ...]}, ...},
  //  "poses": [[x, y, z, qx, qy, qz, qw for each body], ...] (one per sample),
  //  "camera": [[x, y, z, qx, qy, qz, qw], ...]}; metres, base frame.
  [[nodiscard]] nlohmann::json to_json() const;

 private:
  struct Body {
    const btCollisionObject* body = nullptr;
    Eigen::Isometry3d T_body_mesh = Eigen::Isometry3d::Identity();
  };
  std::vector<Body> bodies_;
  nlohmann::json bodies_json_ = nlohmann::json::array();
  std::vector<std::pair<std::string, std::shared_ptr<const RenderMesh>>> meshes_;
  std::vector<std::vector<float>> poses_;
  std::vector<std::vector<float>> camera_;
};

}  // namespace ggtwin::sim
