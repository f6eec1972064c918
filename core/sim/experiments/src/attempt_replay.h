// The scene of one attempt for the 3-D replay that `ggtwin report` writes: every
// collision body's mesh (table, objects, arm links, fingers) in its own frame, and its
// pose at every control cycle, with the wrist camera's pose and the detector's frames.
// Kept in the attempt's evidence file beside the cycle-by-cycle contacts; the meshes
// go to the run's mesh store, once per run (ggtwin/sim/evidence_meshes.h). Read-only
// on the world.
#pragma once

#include <btBulletCollisionCommon.h>

#include <Eigen/Geometry>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "decision_frames.h"
#include "ggtwin/depth_frame.h"
#include "ggtwin/grasp_detector.h"
#include "ggtwin/sim/physics_world.h"
#include "ggtwin/sim/render_mesh.h"

namespace ggtwin::sim {

class AttemptReplay {
 public:
  AttemptReplay(const PhysicsWorld& world, const FingerBodies& fingers);
  // After each control cycle, with the camera's pose then.
  void sample(const Eigen::Isometry3d& T_base_camera);
  // Each depth frame the detector was given (attempt time t_s), as decision_frames.h
  // keeps it.
  void frame(double t_s, const DepthFrame& frame, const Detection* detection) {
    frames_.add(t_s, frame, detection);
  }
  // A distinct mesh of the scene: the text of its file ({"v": [x, y, z, ...], "f":
  // [i, j, k, ...]}) and that text's content hash.
  struct MeshFile {
    std::string hash, text;
  };
  // Built only for the attempts whose evidence is kept.
  [[nodiscard]] std::vector<MeshFile> mesh_files() const;
  // {"bodies": [{"name", "kind": table|object|finger_left|finger_right|robot, "mesh": HASH}],
  //  "meshes": {HASH: "meshes/HASH.json", ...} (relative to the evidence file),
  //  "poses": [[x, y, z, qx, qy, qz, qw for each body], ...] (one per sample),
  //  "camera": [[x, y, z, qx, qy, qz, qw], ...],
  //  "frames": DecisionFrames::to_json()}; metres, base frame. `meshes`: mesh_files().
  [[nodiscard]] nlohmann::json to_json(const std::vector<MeshFile>& meshes) const;

 private:
  struct Body {
    const btCollisionObject* body = nullptr;
    Eigen::Isometry3d T_body_mesh = Eigen::Isometry3d::Identity();
    std::size_t mesh = 0;  // into meshes_
  };
  std::vector<Body> bodies_;
  nlohmann::json bodies_json_ = nlohmann::json::array();  // without their meshes' hashes
  std::vector<std::shared_ptr<const RenderMesh>> meshes_;
  std::vector<std::vector<double>> poses_;
  std::vector<std::vector<double>> camera_;
  DecisionFrames frames_;
};

}  // namespace ggtwin::sim
