#include "grasp_overlay.h"

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "ggtwin/error.h"

namespace ggtwin::cli {
namespace {

cv::Mat depth_to_bgr(const DepthImage& depth) {
  cv::Mat d(depth.height, depth.width, CV_32F, const_cast<float*>(depth.depth_m.data()));
  cv::Mat valid(d.size(), CV_8U);
  for (int r = 0; r < d.rows; ++r)
    for (int c = 0; c < d.cols; ++c)
      valid.at<unsigned char>(r, c) = std::isfinite(d.at<float>(r, c)) ? 255 : 0;
  double lo = 0, hi = 1;
  cv::minMaxLoc(d, &lo, &hi, nullptr, nullptr, valid);
  cv::Mat grey;
  d.convertTo(grey, CV_8U, hi > lo ? -255.0 / (hi - lo) : 0.0,
              hi > lo ? 255.0 * hi / (hi - lo) : 128.0);
  grey.setTo(0, ~valid);
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);  // near is bright
  return bgr;
}

void draw_grasp(cv::Mat& img, const ImageGrasp& g, const cv::Scalar& colour, int thickness) {
  // Axis (cos, -sin) in (u, v); the rectangle spans the opening along it and half of
  // that across it, the jaw size the GG-CNN reference draws.
  const cv::Point2f axis(static_cast<float>(std::cos(g.angle_rad)),
                         static_cast<float>(-std::sin(g.angle_rad)));
  const cv::Point2f across(-axis.y, axis.x);
  const cv::Point2f c(static_cast<float>(g.u_px), static_cast<float>(g.v_px));
  const float half_w = static_cast<float>(g.width_px / 2.0),
              half_j = static_cast<float>(g.width_px / 4.0);
  const cv::Point2f p[4] = {
      c + axis * half_w + across * half_j, c - axis * half_w + across * half_j,
      c - axis * half_w - across * half_j, c + axis * half_w - across * half_j};
  for (int i = 0; i < 4; ++i) {
    // Sides 1 and 3 cross the axis at its ends: those are the jaws, drawn in colour.
    const cv::Scalar col = (i % 2 == 1) ? colour : cv::Scalar(255, 255, 255);
    cv::line(img, p[i], p[(i + 1) % 4], col, thickness, cv::LINE_AA);
  }
  cv::circle(img, c, thickness + 1, colour, cv::FILLED, cv::LINE_AA);
}

void write_png_atomically(const std::filesystem::path& png, const cv::Mat& img) {
  const std::filesystem::path tmp = png.string() + ".tmp.png";
  if (!cv::imwrite(tmp.string(), img)) throw InputError(png.string() + ": cannot write PNG");
  std::filesystem::rename(tmp, png);
}

}  // namespace

void write_depth_with_grasp(const std::filesystem::path& png, const DepthImage& depth,
                            const ImageGrasp* grasp, const std::string& caption) {
  cv::Mat img = depth_to_bgr(depth);
  if (grasp != nullptr)
    draw_grasp(img, *grasp, cv::Scalar(0, 0, 255), std::max(1, depth.width / 320));
  cv::putText(img, caption, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 255, 0}, 1, cv::LINE_AA);
  write_png_atomically(png, img);
}

void write_grasp_overlay(const std::filesystem::path& png, const DepthImage& depth,
                         const Detection& det, const dataset::BinaryMask* mask,
                         const std::string& caption) {
  cv::Mat left = depth_to_bgr(depth);
  const int thickness = std::max(1, depth.width / 320);
  if (mask != nullptr && mask->width == depth.width && mask->height == depth.height) {
    cv::Mat m(mask->height, mask->width, CV_8U, const_cast<std::uint8_t*>(mask->bits.data()));
    std::vector<std::vector<cv::Point>> outline;
    cv::findContours(m.clone(), outline, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(left, outline, -1, cv::Scalar(0, 220, 0), thickness, cv::LINE_AA);
  }
  for (std::size_t i = det.image_grasps.size(); i-- > 0;) {
    draw_grasp(left, det.image_grasps[i], i == 0 ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 200, 255),
               thickness);
  }
  cv::Mat right(left.rows, left.rows, CV_8UC3, cv::Scalar(0, 0, 0));
  if (det.map.size > 0) {
    cv::Mat q(det.map.size, det.map.size, CV_32F, const_cast<float*>(det.map.quality.data()));
    cv::Mat q8, coloured;
    q.convertTo(q8, CV_8U, 255.0);  // Q in [0, 1]; out of range saturates
    cv::applyColorMap(q8, coloured, cv::COLORMAP_VIRIDIS);
    cv::resize(coloured, right, right.size(), 0, 0, cv::INTER_NEAREST);
  }
  cv::Mat both;
  cv::hconcat(left, right, both);
  cv::putText(both, caption, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 255, 0}, 1, cv::LINE_AA);
  cv::putText(both, "Q (crop)", {left.cols + 8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255},
              1, cv::LINE_AA);
  write_png_atomically(png, both);
}

}  // namespace ggtwin::cli
