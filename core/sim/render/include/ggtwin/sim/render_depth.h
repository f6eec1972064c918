// Depth renderers of a RenderInstance scene (render_mesh.h) seen from a pinhole camera:
// "egl" (OpenGL 4.5 through EGL with no display: a GPU's EGL device, else Mesa's
// surfaceless platform, i.e. llvmpipe) and "raycast" (Bullet triangle ray tests, CPU).
//
// Output: metric depth along the optical axis (camera frame: z forward, x right, y down),
// row-major, pixel (u = column, v = row) sampled at exactly the ray that
// CameraIntrinsics::deproject(u, v, z) gives back; NaN where nothing is hit within
// far_m. Geometry closer than near_m is clipped (keep near_m below the camera's minimum
// range so that close objects still occlude; the SR300 model invalidates them).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ggtwin/camera_intrinsics.h"
#include "ggtwin/depth_image.h"
#include "ggtwin/sim/render_mesh.h"

namespace ggtwin::sim {

struct RenderedDepth {
  DepthImage depth;  // metres along z; NaN = nothing hit
  // The visible surface's no_return_level per pixel (0: it returns depth).
  std::vector<std::uint8_t> no_return;
};

class DepthRenderer {
 public:
  virtual ~DepthRenderer();
  [[nodiscard]] virtual std::string name() const = 0;  // "egl" or "raycast"
  // One-line description, e.g. the GL renderer string or the thread count.
  [[nodiscard]] virtual std::string description() const = 0;
  virtual RenderedDepth render(const std::vector<RenderInstance>& scene,
                               const CameraIntrinsics& intrinsics,
                               const Eigen::Isometry3d& T_base_camera) = 0;
};

struct DepthRendererOptions {
  std::string backend = "egl";  // egl | raycast
  double near_m = 0.01;
  double far_m = 10.0;
  // EGL: "auto" (a hardware EGL device, else Mesa surfaceless, else any EGL device),
  // "surfaceless" or "device" (with egl_device: index among eglQueryDevicesEXT).
  std::string egl_platform = "auto";
  int egl_device = -1;
  int raycast_threads = 2;
  // EGL: skip the back faces of closed convex meshes (RenderMesh::closed_outward), which
  // are never the nearest surface; a third less rasterising, the same depth.
  bool cull_back_faces = true;
};

// Throws InputError when the backend cannot start, naming what is missing (e.g. "no
// EGL display: EGL_MESA_platform_surfaceless not supported" or "EGL device 7 not
// found: 1 device"), and ConfigError-free InputError for an unknown backend name.
std::unique_ptr<DepthRenderer> make_depth_renderer(const DepthRendererOptions& options);

// The OpenGL projection used by the EGL backend (column-vector convention, reversed-Z
// with an infinite far plane and clip depth in [0, 1]: window depth = near_m / z):
// pixel centre (u + 0.5, v + 0.5) in window coordinates is image pixel (u, v), rows
// counted from the top, so glReadPixels row v is image row v with no flip.
Eigen::Matrix4d gl_projection(const CameraIntrinsics& intrinsics, double near_m);

}  // namespace ggtwin::sim
