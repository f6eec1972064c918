#include "ggtwin/dataset/rectangle_metric.h"

#include <algorithm>
#include <cmath>

namespace ggtwin::dataset {
namespace {

using Polygon = std::vector<Eigen::Vector2d>;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double signed_area(const Polygon& p) {
  double s = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) s += cross(p[i], p[(i + 1) % p.size()]);
  return s / 2.0;
}

Polygon counter_clockwise(const GraspRectangle& r) {
  const auto c = r.corners();
  Polygon p(c.begin(), c.end());
  if (signed_area(p) < 0) std::reverse(p.begin(), p.end());
  return p;
}

// Sutherland-Hodgman: `subject` clipped by the convex, counter-clockwise `clip`.
Polygon clip_convex(Polygon subject, const Polygon& clip) {
  for (std::size_t e = 0; e < clip.size() && !subject.empty(); ++e) {
    const Eigen::Vector2d a = clip[e], b = clip[(e + 1) % clip.size()];
    auto side = [&](const Eigen::Vector2d& p) { return cross(b - a, p - a); };
    Polygon out;
    for (std::size_t i = 0; i < subject.size(); ++i) {
      const Eigen::Vector2d p = subject[i], q = subject[(i + 1) % subject.size()];
      const double sp = side(p), sq = side(q);
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
    }
    subject = std::move(out);
  }
  return subject;
}

}  // namespace

double rectangle_iou(const GraspRectangle& a, const GraspRectangle& b) {
  const double area_a = a.opening_px * a.jaw_px, area_b = b.opening_px * b.jaw_px;
  if (!(area_a > 0.0) || !(area_b > 0.0)) return 0.0;
  const Polygon inter = clip_convex(counter_clockwise(a), counter_clockwise(b));
  const double area_i = inter.size() < 3 ? 0.0 : std::abs(signed_area(inter));
  const double area_u = area_a + area_b - area_i;
  return area_u > 0.0 ? std::clamp(area_i / area_u, 0.0, 1.0) : 0.0;
}

double grasp_angle_difference(double a_rad, double b_rad) {
  return std::abs(wrap_grasp_angle(a_rad - b_rad));
}

bool rectangle_matches(const GraspRectangle& predicted, const std::vector<GraspRectangle>& truth,
                       const RectangleMetricOptions& options) {
  for (const GraspRectangle& t : truth) {
    if (grasp_angle_difference(predicted.angle_rad, t.angle_rad) > options.max_angle_rad) continue;
    if (rectangle_iou(predicted, t) > options.min_iou) return true;
  }
  return false;
}

int first_match_in_top_k(const std::vector<ImageGrasp>& ranked,
                         const std::vector<GraspRectangle>& truth, int k,
                         const RectangleMetricOptions& options) {
  const int n = std::min(k, static_cast<int>(ranked.size()));
  for (int i = 0; i < n; ++i) {
    const GraspRectangle p = GraspRectangle::from_image_grasp(ranked[static_cast<std::size_t>(i)]);
    if (rectangle_matches(p, truth, options)) return i;
  }
  return -1;
}

}  // namespace ggtwin::dataset
