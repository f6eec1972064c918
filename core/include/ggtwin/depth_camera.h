// Role "camera": a depth camera (simulated SR300, real SR300, file playback, ...).
#pragma once

#include <optional>

#include "ggtwin/depth_frame.h"
#include "ggtwin/plugin.h"

namespace ggtwin {

class DepthCamera : public Plugin {
 public:
  ~DepthCamera() override;
  [[nodiscard]] virtual CameraIntrinsics intrinsics() const = 0;
  // The newest frame not returned before, or nullopt when none is ready yet.
  // T_base_camera is filled from the camera's mounting (see set_mount_pose).
  virtual std::optional<DepthFrame> grab() = 0;
  // Where the camera is now, for cameras carried by an arm (T_base_camera per frame).
  virtual void set_mount_pose(const Eigen::Isometry3d& T_base_camera);
};

}  // namespace ggtwin
