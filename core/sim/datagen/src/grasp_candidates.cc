#include "ggtwin/sim/datagen/grasp_candidates.h"

#include <algorithm>
#include <cmath>

#include "ggtwin/grasp_transforms.h"

namespace ggtwin::sim::datagen {
namespace {

// Heights of every pixel's surface above the table (NaN where the depth is invalid).
std::vector<double> height_map(const DepthImage& depth, const CameraIntrinsics& K,
                               const Eigen::Isometry3d& T_base_camera, double table_z_m) {
  std::vector<double> h(depth.depth_m.size(), std::nan(""));
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const float d = depth.at(v, u);
      if (!DepthImage::valid(d)) continue;
      const Eigen::Vector3d p = T_base_camera * K.deproject(u, v, d);
      h[static_cast<std::size_t>(v) * static_cast<std::size_t>(depth.width) +
        static_cast<std::size_t>(u)] = p.z() - table_z_m;
    }
  }
  return h;
}

struct Extent {
  double minus_px = 0.0, plus_px = 0.0;  // object extent from the centre along -dir, +dir
};

// Walks from (u, v) along +-dir until the surface is no higher than floor_m (or the
// depth is invalid, or the image ends), at most max_px.
Extent object_extent(const std::vector<double>& h, int width, int height, double u, double v,
                     const Eigen::Vector2d& dir, double floor_m, double max_px) {
  Extent e;
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? -1.0 : 1.0;
    double reach = max_px;
    for (double s = 1.0; s <= max_px; s += 1.0) {
      const int uu = static_cast<int>(std::lround(u + sign * s * dir.x()));
      const int vv = static_cast<int>(std::lround(v + sign * s * dir.y()));
      if (uu < 0 || vv < 0 || uu >= width || vv >= height) {
        reach = s;
        break;
      }
      const double hh = h[static_cast<std::size_t>(vv) * static_cast<std::size_t>(width) +
                          static_cast<std::size_t>(uu)];
      if (!(hh > floor_m)) {  // NaN counts as an edge: the SR300 loses depth at edges
        reach = s - 0.5;
        break;
      }
    }
    (side == 0 ? e.minus_px : e.plus_px) = reach;
  }
  return e;
}

}  // namespace

Eigen::Isometry3d vertical_tool_pose(const Eigen::Vector3d& p_base_m, double phi_rad) {
  const Eigen::Vector3d x(std::cos(phi_rad), std::sin(phi_rad), 0.0);
  const Eigen::Vector3d z(0.0, 0.0, -1.0);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = p_base_m;
  return T;
}

std::vector<GraspCandidate> sample_candidates(const DepthImage& depth, const CameraIntrinsics& K,
                                              const Eigen::Isometry3d& T_base_camera,
                                              double table_z_m, const CandidateOptions& o,
                                              Rng& rng) {
  const std::vector<double> h = height_map(depth, K, T_base_camera, table_z_m);
  std::vector<int> object_px, valid_px;
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (std::isnan(h[i])) continue;
    valid_px.push_back(static_cast<int>(i));
    if (h[i] > o.object_min_height_m) object_px.push_back(static_cast<int>(i));
  }
  std::vector<GraspCandidate> out;
  if (valid_px.size() < 16) return out;
  auto pick = [&rng](const std::vector<int>& v) {
    return v[static_cast<std::size_t>(rng.uniform_int(0, static_cast<int>(v.size()) - 1))];
  };
  auto height_at = [&](int u, int v) {
    return h[static_cast<std::size_t>(v) * static_cast<std::size_t>(depth.width) +
             static_cast<std::size_t>(u)];
  };
  for (int n = 0; n < o.count; ++n) {
    const bool on_object = !object_px.empty() && rng.chance(o.object_fraction);
    const int idx = on_object ? pick(object_px) : pick(valid_px);
    double u = idx % depth.width, v = static_cast<double>(idx / depth.width);
    const double angle = rng.uniform(-0.5 * M_PI, 0.5 * M_PI);
    const double margin_m = rng.uniform(o.margin_min_m, o.margin_max_m);
    const double random_opening_m = rng.uniform(o.min_opening_m, o.max_opening_m);
    double depth_m = depth.at(static_cast<int>(v), static_cast<int>(u));
    const double surface_h = height_at(static_cast<int>(u), static_cast<int>(v));
    const double tool_h = std::max(surface_h - o.grasp_depth_m, o.min_tool_height_m);

    double opening_m = random_opening_m;
    if (surface_h > o.object_min_height_m) {
      // Everything along the line the pads would land on is "object".
      const Eigen::Vector2d dir(std::cos(angle), -std::sin(angle));
      const double floor_m = tool_h - o.pad_below_tool_m + 0.002;
      const double max_px = 2.0 * o.max_opening_m * K.fx / depth_m;
      // The pads are jaw_m wide: the object must fit between them along the centre line
      // and along both pad edges.
      const Eigen::Vector2d across(-dir.y(), dir.x());
      const double half_jaw_px = 0.5 * o.jaw_m * K.fx / depth_m;
      Extent e;
      for (double off : {0.0, -half_jaw_px, half_jaw_px}) {
        const Extent line = object_extent(h, depth.width, depth.height, u + off * across.x(),
                                          v + off * across.y(), dir, floor_m, max_px);
        e.minus_px = std::max(e.minus_px, line.minus_px);
        e.plus_px = std::max(e.plus_px, line.plus_px);
      }
      const double shift_px = 0.5 * (e.plus_px - e.minus_px);
      const double nu = u + shift_px * dir.x(), nv = v + shift_px * dir.y();
      const int iu = static_cast<int>(std::lround(nu)), iv = static_cast<int>(std::lround(nv));
      if (iu >= 0 && iv >= 0 && iu < depth.width && iv < depth.height &&
          DepthImage::valid(depth.at(iv, iu))) {
        u = iu;
        v = iv;
        depth_m = depth.at(iv, iu);
      }
      opening_m = (e.plus_px + e.minus_px) * depth_m / K.fx + 2.0 * margin_m;
    }
    opening_m = std::clamp(opening_m, o.min_opening_m, o.max_opening_m);

    GraspCandidate c;
    c.on_object = on_object;
    c.surface_depth_m = depth_m;
    c.opening_m = opening_m;
    c.image.u_px = u;
    c.image.v_px = v;
    c.image.angle_rad = wrap_grasp_angle(angle);
    c.image.width_px = opening_m * K.fx / depth_m;
    c.image.quality = 1.0;
    c.jaw_px = o.jaw_m * K.fx / depth_m;
    const WorldGrasp w = image_to_world(c.image, depth_m, K, T_base_camera);
    // The tool height follows the (possibly moved) centre's surface.
    const double centre_h = w.position_m.z() - table_z_m;
    const double z_tool = table_z_m + std::max(centre_h - o.grasp_depth_m, o.min_tool_height_m);
    c.T_base_tool = vertical_tool_pose({w.position_m.x(), w.position_m.y(), z_tool}, w.angle_rad);
    out.push_back(c);
  }
  return out;
}

}  // namespace ggtwin::sim::datagen
