// Detector "nearest_surface_detector": a model-free baseline. The pixels within `band_m`
// of the highest valid point (height in the base frame, so a tilted wrist camera's
// closest table corner does not win; for a camera looking straight down this is the
// nearest depth) form the top surface; the grasp sits at their centroid and
// closes across their narrow principal axis. Quality is the surface's elongation,
// 1 - lambda_min / lambda_max (elongated tops are easier to pinch across).
// It produces no pixelwise grasp map.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ggtwin/error.h"
#include "ggtwin/grasp_detector.h"
#include "ggtwin/grasp_transforms.h"

namespace {

class NearestSurfaceDetector final : public ggtwin::GraspDetector {
 public:
  void configure(const ggtwin::PluginContext& ctx) override {
    band_m_ = ctx.params.get_double("band_m", 0.02,
                                    "the top surface: the pixels within this of the highest point");
    if (!(band_m_ > 0.0)) ctx.params.fail("band_m", "must be positive");
  }

  ggtwin::Detection detect(const ggtwin::DepthFrame& frame) override {
    const ggtwin::DepthImage& img = frame.image;
    if (img.empty()) throw ggtwin::InputError("nearest_surface_detector: empty depth image");
    // Height of every valid pixel's point in the base frame.
    const ggtwin::CameraIntrinsics& k = frame.intrinsics;
    const Eigen::Matrix3d R = frame.T_base_camera.linear();
    const Eigen::Vector3d t = frame.T_base_camera.translation();
    std::vector<float> height_m(img.depth_m.size(), -std::numeric_limits<float>::infinity());
    float top_m = -std::numeric_limits<float>::infinity();
    for (int r = 0; r < img.height; ++r) {
      for (int c = 0; c < img.width; ++c) {
        const float d = img.at(r, c);
        if (!ggtwin::DepthImage::valid(d)) continue;
        const Eigen::Vector3d p_cam = k.deproject(c, r, d);
        const auto h = static_cast<float>(R.row(2).dot(p_cam) + t.z());
        height_m[static_cast<std::size_t>(r) * img.width + c] = h;
        top_m = std::max(top_m, h);
      }
    }
    if (!std::isfinite(top_m))
      throw ggtwin::InputError("nearest_surface_detector: no valid depth pixel");
    // First and second moments of the top surface, in pixels.
    double n = 0, su = 0, sv = 0, suu = 0, svv = 0, suv = 0, sz = 0;
    for (int r = 0; r < img.height; ++r) {
      for (int c = 0; c < img.width; ++c) {
        const float d = img.at(r, c);
        if (height_m[static_cast<std::size_t>(r) * img.width + c] < top_m - band_m_) continue;
        n += 1;
        su += c;
        sv += r;
        suu += static_cast<double>(c) * c;
        svv += static_cast<double>(r) * r;
        suv += static_cast<double>(c) * r;
        sz += d;
      }
    }
    const double mu = su / n, mv = sv / n;
    Eigen::Matrix2d cov;
    cov << suu / n - mu * mu, suv / n - mu * mv, suv / n - mu * mv, svv / n - mv * mv;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    const Eigen::Vector2d minor = eig.eigenvectors().col(0);  // ascending eigenvalues
    const double lmin = std::max(eig.eigenvalues()(0), 0.0),
                 lmax = std::max(eig.eigenvalues()(1), 1e-12);

    ggtwin::ImageGrasp g;
    g.u_px = mu;
    g.v_px = mv;
    g.angle_rad = ggtwin::wrap_grasp_angle(std::atan2(-minor.y(), minor.x()));
    g.width_px = 4.0 * std::sqrt(lmin);  // +-2 sigma across the narrow axis
    g.quality = 1.0 - lmin / lmax;
    const double depth_m = sz / n;

    ggtwin::Detection det;
    det.image_grasps.push_back(g);
    det.world_grasps.push_back(
        ggtwin::image_to_world(g, depth_m, frame.intrinsics, frame.T_base_camera));
    det.depth_m.push_back(depth_m);
    return det;
  }

 private:
  double band_m_ = 0.02;
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(NearestSurfaceDetector, "nearest_surface_detector", "detector",
                       "model-free baseline: grasp across the nearest surface's narrow axis")
