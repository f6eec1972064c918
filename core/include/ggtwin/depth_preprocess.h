// GG-CNN input preparation (paper Sec. V-D), shared by the detector and training so
// the two can never disagree: square crop -> resize -> inpaint invalid pixels ->
// subtract the mean -> clip to +-1.
#pragma once

#include <vector>

#include "ggtwin/depth_image.h"

namespace ggtwin {

struct CropWindow {
  int row0 = 0, col0 = 0;  // top-left corner in the input image, px
  int size = 0;            // side of the square in input pixels
  int output_size = 300;   // side after resizing

  // Network pixel (row, col) -> input image pixel (v, u), pixel centres aligned.
  [[nodiscard]] double input_u(double col) const { return col0 + (col + 0.5) * scale() - 0.5; }
  [[nodiscard]] double input_v(double row) const { return row0 + (row + 0.5) * scale() - 0.5; }
  [[nodiscard]] double output_col(double u) const { return (u - col0 + 0.5) / scale() - 0.5; }
  [[nodiscard]] double output_row(double v) const { return (v - row0 + 0.5) / scale() - 0.5; }
  [[nodiscard]] double scale() const { return static_cast<double>(size) / output_size; }
};

// A square of side `crop_px` centred in the image (clamped to fit). crop_px <= 0 or
// larger than the short side uses the short side. Throws InputError on an empty image.
CropWindow centred_crop(const DepthImage& image, int crop_px, int output_size = 300);
// A square of side `crop_px` centred on (centre_v, centre_u), shifted to fit inside.
CropWindow crop_around(const DepthImage& image, double centre_v, double centre_u, int crop_px,
                       int output_size = 300);

struct PreparedDepth {
  CropWindow window;
  std::vector<float> depth_m;     // output_size^2, inpainted, metres (for back-projection)
  std::vector<float> network_in;  // output_size^2, depth - mean, clipped to [-1, 1]
  double mean_depth_m = 0.0;
  double invalid_fraction = 0.0;  // of the resized crop, before inpainting
};

// Throws InputError when the crop holds no valid depth at all.
PreparedDepth prepare_depth(const DepthImage& image, const CropWindow& window);

}  // namespace ggtwin
