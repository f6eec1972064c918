// make_depth_renderer and the shared projection convention (render_depth.h).
#include "ggtwin/sim/render_depth.h"

#include "ggtwin/error.h"
#include "render_backends.h"

namespace ggtwin::sim {

DepthRenderer::~DepthRenderer() = default;

std::unique_ptr<DepthRenderer> make_depth_renderer(const DepthRendererOptions& options) {
  if (!(options.near_m > 0.0) || !(options.far_m > options.near_m))
    throw InputError("depth renderer: need 0 < near_m < far_m");
  if (options.backend == "egl") return detail::make_egl_renderer(options);
  if (options.backend == "raycast") return detail::make_raycast_renderer(options);
  throw InputError("depth renderer: unknown backend '" + options.backend +
                   "' (expected egl or raycast)");
}

Eigen::Matrix4d gl_projection(const CameraIntrinsics& k, double near_m) {
  // Window x = fx X/Z + cx + 0.5 = u + 0.5 and window y = fy Y/Z + cy + 0.5 = v + 0.5:
  // fragment (column u, row v) has its centre exactly on the ray of pixel (u, v).
  const double w = k.width, h = k.height;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * k.fx / w;
  P(0, 2) = 2.0 * (k.cx + 0.5) / w - 1.0;
  P(1, 1) = 2.0 * k.fy / h;
  P(1, 2) = 2.0 * (k.cy + 0.5) / h - 1.0;
  P(2, 3) = near_m;  // clip z = near, clip w = Z: depth = near / Z (reversed, infinite far)
  P(3, 2) = 1.0;
  return P;
}

}  // namespace ggtwin::sim
