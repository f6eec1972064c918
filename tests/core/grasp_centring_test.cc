// Centring on depth: an inclined camera's view of a ball and of a box, ray-cast
// analytically, with GG-CNN's centre put where it tends to land on a ball (the pixel
// looking at the ball's centre, whose surface point is on the near flank).
#include "ggtwin/grasp_centring.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <optional>

namespace ggtwin {
namespace {

constexpr double kF = 300.0, kC = 149.5;  // a 300 px grid
constexpr int kGrid = 300;

struct Scene {
  Eigen::Vector3d camera{-0.15, 0.0, 0.40};
  Eigen::Matrix3d R;  // base <- camera: x right, y down, z forward
  enum class Kind { ball, box } kind = Kind::ball;
  Eigen::Vector3d centre{0.0, 0.0, 0.033};
  double radius_m = 0.033;                 // ball
  Eigen::Vector3d half{0.02, 0.02, 0.02};  // box

  Scene() {
    const Eigen::Vector3d z = (Eigen::Vector3d(0, 0, 0.03) - camera).normalized();
    const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitY()).normalized();
    R.col(0) = x;
    R.col(1) = z.cross(x);
    R.col(2) = z;
  }
  [[nodiscard]] Eigen::Vector3d ray(double col, double row) const {
    return (R * Eigen::Vector3d((col - kC) / kF, (row - kC) / kF, 1.0)).normalized();
  }
  // Nearest hit of the object or the table (z = 0).
  [[nodiscard]] std::optional<Eigen::Vector3d> hit(int col, int row) const {
    if (col < 0 || row < 0 || col >= kGrid || row >= kGrid) return std::nullopt;
    const Eigen::Vector3d d = ray(col, row);
    double t = d.z() < 0 ? -camera.z() / d.z() : std::numeric_limits<double>::infinity();
    if (kind == Kind::ball) {
      const Eigen::Vector3d oc = camera - centre;
      const double b = oc.dot(d), c = oc.squaredNorm() - radius_m * radius_m;
      const double disc = b * b - c;
      if (disc >= 0 && -b - std::sqrt(disc) > 0) t = std::min(t, -b - std::sqrt(disc));
    } else {  // slab test
      double t0 = 0, t1 = std::numeric_limits<double>::infinity();
      for (int i = 0; i < 3; ++i) {
        const double a = (centre[i] - half[i] - camera[i]) / d[i];
        const double b = (centre[i] + half[i] - camera[i]) / d[i];
        t0 = std::max(t0, std::min(a, b));
        t1 = std::min(t1, std::max(a, b));
      }
      if (t0 <= t1) t = std::min(t, t0);
    }
    return camera + t * d;
  }
  // The grid pixel looking at `p`.
  [[nodiscard]] Eigen::Vector2d pixel_of(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d c = R.transpose() * (p - camera);
    return {kF * c.x() / c.z() + kC, kF * c.y() / c.z() + kC};
  }
};

CentredGrasp centre_at(const Scene& s, const Eigen::Vector2d& px, double world_angle_rad,
                       double image_angle_rad, const CentringOptions& o = {}) {
  ImageGrasp g;
  g.u_px = std::round(px.x());
  g.v_px = std::round(px.y());
  g.angle_rad = image_angle_rad;
  g.width_px = 40.0;
  WorldGrasp w;
  w.position_m = *s.hit(static_cast<int>(g.u_px), static_cast<int>(g.v_px));
  w.angle_rad = world_angle_rad;
  w.width_m = 0.03;
  const double range_m = (w.position_m - s.camera).norm();
  return centre_grasp_on_depth(
      g, w, [&s](int c, int r) { return s.hit(c, r); }, kF / range_m, o);
}

TEST(GraspCentring, MovesAGraspOnABallsNearFlankToItsCentre) {
  const Scene s;
  const Eigen::Vector2d px = s.pixel_of(s.centre);
  const Eigen::Vector3d flank =
      *s.hit(static_cast<int>(std::round(px.x())), static_cast<int>(std::round(px.y())));
  ASSERT_LT(flank.x(), -0.010);  // the camera sees the ball's middle 10+ mm short of it
  const CentredGrasp c = centre_at(s, px, 0.0, 0.0);
  ASSERT_TRUE(c.moved);
  EXPECT_NEAR(c.world.position_m.x(), 0.0, 0.003);
  EXPECT_NEAR(c.world.position_m.y(), flank.y(), 1e-9);  // only along the closing axis
  EXPECT_NEAR(c.extent_m, 0.062, 0.006);
  EXPECT_GE(c.world.width_m, c.extent_m);
  // The image pixel follows the centre along the closing line.
  EXPECT_GT(c.image.u_px, std::round(px.x()));
  EXPECT_EQ(c.image.v_px, std::round(px.y()));
}

TEST(GraspCentring, CentresAnOffCentreGraspOnABox) {
  Scene s;
  s.kind = Scene::Kind::box;
  s.centre = {0.0, 0.0, 0.02};
  const Eigen::Vector2d px = s.pixel_of({0.012, 0.0, 0.04});  // on the top, 12 mm off
  const CentredGrasp c = centre_at(s, px, 0.0, 0.0);
  ASSERT_TRUE(c.moved);
  EXPECT_NEAR(c.world.position_m.x(), 0.0, 0.002);
  EXPECT_NEAR(c.world.position_m.z(), 0.04, 1e-6);  // still on the top face
  EXPECT_NEAR(c.extent_m, 0.04, 0.003);
}

TEST(GraspCentring, LeavesAGraspAloneOnAnObjectWiderThanTheOpening) {
  Scene s;
  s.kind = Scene::Kind::box;
  s.half = {0.05, 0.05, 0.02};
  s.centre = {0.0, 0.0, 0.02};
  const Eigen::Vector2d px = s.pixel_of({0.02, 0.0, 0.04});
  const CentredGrasp c = centre_at(s, px, 0.0, 0.0);
  EXPECT_FALSE(c.moved);
  EXPECT_GT(c.extent_m, 0.07);
  EXPECT_EQ(c.image.u_px, std::round(px.x()));
}

TEST(GraspCentring, MovesNoFurtherThanTheLimit) {
  Scene s;
  s.kind = Scene::Kind::box;
  s.centre = {0.0, 0.0, 0.02};
  CentringOptions o;
  o.max_shift_m = 0.004;
  const Eigen::Vector2d px = s.pixel_of({0.012, 0.0, 0.04});
  const Eigen::Vector3d start =
      *s.hit(static_cast<int>(std::round(px.x())), static_cast<int>(std::round(px.y())));
  const CentredGrasp c = centre_at(s, px, 0.0, 0.0, o);
  ASSERT_TRUE(c.moved);
  EXPECT_NEAR(c.world.position_m.x(), start.x() - 0.004, 1e-9);
}

TEST(GraspCentring, DoesNothingWithoutDepthAtTheCentre) {
  const Scene s;
  ImageGrasp g;
  g.u_px = -5;  // off the grid
  WorldGrasp w;
  const CentredGrasp c = centre_grasp_on_depth(
      g, w, [&s](int col, int row) { return s.hit(col, row); }, 700.0, CentringOptions{});
  EXPECT_FALSE(c.moved);
}

// A scale from a depth of ~0 (inpainting over a view lost below the camera's minimum
// range) puts the pad-edge walks' starts ~1e28 px off the grid: they end at once, and
// the centre line's walk at the grid's edge, instead of circling one pixel forever.
TEST(GraspCentring, EndsOnAnAbsurdScale) {
  ImageGrasp g;
  g.u_px = 150;
  g.v_px = 150;
  g.angle_rad = M_PI / 4;  // both pad-edge starts far off the grid, in u and in v
  WorldGrasp w;
  w.angle_rad = M_PI / 4;
  const SurfaceLookup plate = [](int col, int row) -> std::optional<Eigen::Vector3d> {
    if (col < 0 || row < 0 || col >= kGrid || row >= kGrid) return std::nullopt;
    return Eigen::Vector3d(0.001 * col, 0.001 * row, 0.05);
  };
  const CentredGrasp c = centre_grasp_on_depth(g, w, plate, 1e30, CentringOptions{});
  EXPECT_TRUE(std::isfinite(c.extent_m));
}

}  // namespace
}  // namespace ggtwin
