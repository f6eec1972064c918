#include "ggtwin/depth_preprocess.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>
#include <string>

#include "ggtwin/error.h"

namespace ggtwin {
namespace {

// The network sees a 300 px square; a crop under 32 px would be stretched more than
// ninefold, finer than any finger, and a grasp read from it would be an artefact of
// the resize. Images that small (a mis-sized or truncated file) are refused.
constexpr int kMinCropSide_px = 32;

}  // namespace

CropWindow centred_crop(const DepthImage& image, int crop_px, int output_size) {
  if (image.empty()) throw InputError("depth image is empty");
  return crop_around(image, (image.height - 1) / 2.0, (image.width - 1) / 2.0, crop_px,
                     output_size);
}

CropWindow crop_around(const DepthImage& image, double centre_v, double centre_u, int crop_px,
                       int output_size) {
  if (image.empty()) throw InputError("depth image is empty");
  const int short_side = std::min(image.width, image.height);
  if (short_side < kMinCropSide_px)
    throw InputError("depth image is " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " px: too small for the detector (needs at " +
                     "least " + std::to_string(kMinCropSide_px) + " px on its short side)");
  CropWindow w;
  w.size = (crop_px <= 0 || crop_px > short_side) ? short_side : crop_px;
  w.output_size = output_size;
  w.row0 = std::clamp(static_cast<int>(std::lround(centre_v - (w.size - 1) / 2.0)), 0,
                      image.height - w.size);
  w.col0 = std::clamp(static_cast<int>(std::lround(centre_u - (w.size - 1) / 2.0)), 0,
                      image.width - w.size);
  return w;
}

PreparedDepth prepare_depth(const DepthImage& image, const CropWindow& window) {
  if (image.empty()) throw InputError("depth image is empty");
  const cv::Mat full(image.height, image.width, CV_32F, const_cast<float*>(image.depth_m.data()));
  cv::Mat crop = full(cv::Rect(window.col0, window.row0, window.size, window.size)).clone();
  // Invalid (NaN, <= 0) become 0 before resizing so they stay marked as missing.
  // NaN (and +-inf) become 0 first, so one comparison marks every invalid pixel.
  for (int r = 0; r < crop.rows; ++r) {
    float* row = crop.ptr<float>(r);
    for (int c = 0; c < crop.cols; ++c) {
      if (!std::isfinite(row[c]) || row[c] < 0.0f) row[c] = 0.0f;
    }
  }
  cv::Mat invalid = crop <= 0.0f;
  cv::Mat resized, mask;
  const cv::Size out(window.output_size, window.output_size);
  if (window.size == window.output_size) {
    resized = crop;
    mask = invalid;
  } else {
    // Bilinear resampling over valid pixels only (normalised convolution): an output
    // pixel is the weighted mean of the valid depths under its kernel, and invalid when
    // less than half of the weight was valid. Holes never leak zeros into depths, and do
    // not grow. (The reference robot code resizes bilinearly too, holes included.)
    cv::Mat valid_f, weight, weighted;
    cv::Mat(~invalid).convertTo(valid_f, CV_32F, 1.0 / 255.0);
    cv::resize(crop, weighted, out, 0, 0, cv::INTER_LINEAR);  // invalid pixels hold 0
    cv::resize(valid_f, weight, out, 0, 0, cv::INTER_LINEAR);
    mask = weight < 0.5f;
    // Where the weight is tiny the ratio is still a mean of valid depths; those pixels
    // are masked and inpainted below, so they need no clearing.
    cv::divide(weighted, cv::max(weight, 1e-6f), resized);
  }
  const double invalid_fraction = static_cast<double>(cv::countNonZero(mask)) / (out.area());
  if (invalid_fraction >= 1.0) throw InputError("depth image has no valid pixel in the crop");
  if (invalid_fraction > 0.0) {
    // OpenCV's inpainting works in a bounded range: scale to [0, 1], pad by one pixel
    // (it misbehaves at the border), inpaint (Navier-Stokes, radius 1), unpad, unscale.
    double max_depth = 0.0;
    cv::minMaxLoc(resized, nullptr, &max_depth);
    cv::Mat padded, padded_mask, filled;
    cv::copyMakeBorder(resized / max_depth, padded, 1, 1, 1, 1, cv::BORDER_DEFAULT);
    cv::copyMakeBorder(mask, padded_mask, 1, 1, 1, 1, cv::BORDER_DEFAULT);
    cv::inpaint(padded, padded_mask, filled, 1.0, cv::INPAINT_NS);
    resized = filled(cv::Rect(1, 1, out.width, out.height)) * max_depth;
  }
  PreparedDepth p;
  p.window = window;
  p.invalid_fraction = invalid_fraction;
  if (!resized.isContinuous()) resized = resized.clone();
  const float* src = resized.ptr<float>(0);
  p.depth_m.assign(src, src + resized.total());
  p.mean_depth_m = cv::mean(resized)[0];
  p.network_in.resize(p.depth_m.size());
  for (std::size_t i = 0; i < p.depth_m.size(); ++i) {
    p.network_in[i] = std::clamp(static_cast<float>(p.depth_m[i] - p.mean_depth_m), -1.0f, 1.0f);
  }
  return p;
}

}  // namespace ggtwin
