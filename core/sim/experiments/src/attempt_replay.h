// The scene of one attempt for the 3-D replay that `ggtwin report` writes: every
// collision body's mesh (table, objects, arm links, fingers) once, in its own frame,
// and its pose at every control cycle, with the wrist camera's pose. Kept in the
// attempt's evidence file beside the cycle-by-cycle contacts. Read-only on the world.
#pragma once

#include <btBulletCollisionCommon.h>

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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
  // Each depth frame the detector was given (attempt time t_s), at most 160 px wide and
  // 8-bit (0: no depth; 1..255 from the frame's nearest to farthest valid depth), with
  // the detector's best grasp in the small image's pixels.
  void frame(double t_s, const DepthFrame& frame, const Detection* detection);
  // {"bodies": [{"name", "kind": table|object|finger_left|finger_right|robot, "mesh"}],
  //  "meshes": {"m0": {"v": [x, y, z, ...], "f": [i, j, k, ...]}, ...},
  //  "poses": [[x, y, z, qx, qy, qz, qw for each body], ...] (one per sample),
  //  "camera": [[x, y, z, qx, qy, qz, qw], ...],
  //  "frames": [{"t_s", "width", "height", "near_m", "far_m", "depth8" (base64), "grasp":
  //              [u, v, angle_rad, width_px] or null}]}; metres, base frame.
  [[nodiscard]] nlohmann::json to_json() const;

 private:
  struct Body {
    const btCollisionObject* body = nullptr;
    Eigen::Isometry3d T_body_mesh = Eigen::Isometry3d::Identity();
  };
  std::vector<Body> bodies_;
  nlohmann::json bodies_json_ = nlohmann::json::array();
  std::vector<std::pair<std::string, std::shared_ptr<const RenderMesh>>> meshes_;
  std::vector<std::vector<double>> poses_;
  std::vector<std::vector<double>> camera_;
  struct Frame {
    double t_s = 0.0;
    int width = 0, height = 0;
    double near_m = 0.0, far_m = 0.0;
    std::vector<std::uint8_t> depth8;
    std::optional<std::array<double, 4>> grasp;  // u, v, angle, width in the small image
  };
  std::vector<Frame> frames_;
};

}  // namespace ggtwin::sim
