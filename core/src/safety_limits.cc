#include "ggtwin/safety_limits.h"

#include <algorithm>
#include <cmath>

namespace ggtwin {
namespace {

double positive(const Params& p, const std::string& key, double fallback) {
  const double v = p.get_double(key, fallback);
  if (!(v > 0.0) || !std::isfinite(v)) p.fail(key, "'" + key + "' must be a positive number");
  return v;
}

Eigen::Vector3d clip_axes(const Eigen::Vector3d& v, double limit) {
  return v.cwiseMax(-limit).cwiseMin(limit);
}

}  // namespace

SafetyConfig parse_safety_config(const Params& p) {
  SafetyConfig c;
  c.max_linear_mps = positive(p, "max_linear_mps", c.max_linear_mps);
  c.max_angular_radps = positive(p, "max_angular_radps", c.max_angular_radps);
  c.max_axis_linear_mps = positive(p, "max_axis_linear_mps", c.max_linear_mps);
  c.max_axis_angular_radps = positive(p, "max_axis_angular_radps", c.max_angular_radps);
  c.lookahead_s = positive(p, "lookahead_s", c.lookahead_s);
  c.armed = p.get_bool("armed", c.armed);
  const auto lo = p.get_vector_opt("workspace_min_m", 3);
  const auto hi = p.get_vector_opt("workspace_max_m", 3);
  if (lo.has_value() != hi.has_value()) {
    p.fail(lo ? "workspace_min_m" : "workspace_max_m",
           "workspace needs both workspace_min_m and workspace_max_m");
  }
  if (lo) {
    if (!(lo->array() < hi->array()).all() || !lo->allFinite() || !hi->allFinite()) {
      p.fail("workspace_max_m", "workspace_max_m must exceed workspace_min_m on every axis");
    }
    c.workspace_base_m = Eigen::AlignedBox3d(Eigen::Vector3d(*lo), Eigen::Vector3d(*hi));
  }
  p.require_all_used();
  return c;
}

SafetyLimits::SafetyLimits(SafetyConfig config) : config_(config), armed_(config.armed) {}

Twist SafetyLimits::limit(const Twist& v, const Eigen::Vector3d& p_base_tool_m,
                          double period_s) const {
  if (!armed_ || !v.linear_mps.allFinite() || !v.angular_radps.allFinite()) return Twist::zero();
  Twist out;
  out.linear_mps =
      clip_axes(clip_norm(v.linear_mps, config_.max_linear_mps), config_.max_axis_linear_mps);
  out.angular_radps = clip_axes(clip_norm(v.angular_radps, config_.max_angular_radps),
                                config_.max_axis_angular_radps);
  if (config_.workspace_base_m) {
    if (!p_base_tool_m.allFinite()) return Twist::zero();
    const double horizon_s = std::max(config_.lookahead_s, period_s);
    const Eigen::AlignedBox3d& box = *config_.workspace_base_m;
    for (int i = 0; i < 3; ++i) {
      // Each interval contains 0, so clipping only shrinks the component: the norm and
      // per-axis limits above still hold.
      const double v_max = std::max(0.0, (box.max()[i] - p_base_tool_m[i]) / horizon_s);
      const double v_min = std::min(0.0, (box.min()[i] - p_base_tool_m[i]) / horizon_s);
      out.linear_mps[i] = std::clamp(out.linear_mps[i], v_min, v_max);
    }
  }
  return out;
}

}  // namespace ggtwin
