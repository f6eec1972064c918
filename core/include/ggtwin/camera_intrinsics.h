// Pinhole intrinsics of a depth camera, in pixels, with Brown-Conrady distortion
// coefficients (k1, k2, p1, p2, k3) kept for drivers; projection here is undistorted.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>

namespace ggtwin {

struct CameraIntrinsics {
  double fx = 0.0, fy = 0.0;  // focal lengths, px
  double cx = 0.0, cy = 0.0;  // principal point, px (column, row)
  int width = 0, height = 0;  // image size, px
  std::array<double, 5> distortion{};

  [[nodiscard]] bool valid() const { return fx > 0 && fy > 0 && width > 0 && height > 0; }
  // Pixel (u = column, v = row) at depth z (m along the optical axis) -> camera frame point.
  [[nodiscard]] Eigen::Vector3d deproject(double u_px, double v_px, double z_m) const;
  // Camera frame point -> pixel (u, v); z must be positive.
  [[nodiscard]] Eigen::Vector2d project(const Eigen::Vector3d& p_camera_m) const;
};

// Reads {"fx","fy","cx"|"ppx","cy"|"ppy","width","height","coeffs"?} from a JSON file
// (the layout of rs-enumerate-devices output as stored in shared/data/camera).
// Throws InputError naming the file and the missing or bad field.
CameraIntrinsics load_intrinsics_json(const std::filesystem::path& path);

}  // namespace ggtwin

namespace ggtwin {
// The SR300 depth stream at 640x480 (one unit's factory calibration, quoted in
// librealsense issue #10838): fx = fy = 472.95, cx = 310.21, cy = 245.26, scaled to
// another image size when asked. Used where no intrinsics are given.
CameraIntrinsics sr300_intrinsics(int width = 640, int height = 480);
}  // namespace ggtwin
