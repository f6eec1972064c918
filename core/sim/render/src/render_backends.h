// The depth renderer backends behind make_depth_renderer (render_depth.h). Internal.
#pragma once

#include <memory>

#include "ggtwin/sim/render_depth.h"

namespace ggtwin::sim::detail {

std::unique_ptr<DepthRenderer> make_egl_renderer(const DepthRendererOptions& options);
std::unique_ptr<DepthRenderer> make_raycast_renderer(const DepthRendererOptions& options);

}  // namespace ggtwin::sim::detail
