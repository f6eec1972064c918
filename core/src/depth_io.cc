#include "ggtwin/depth_io.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "ggtwin/error.h"
#include "ggtwin/npy.h"

namespace ggtwin {
namespace {

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

void invalidate_non_positive(DepthImage& img) {
  for (float& d : img.depth_m) {
    if (!(d > 0.0f) || !std::isfinite(d)) d = std::numeric_limits<float>::quiet_NaN();
  }
}

DepthImage from_npy(const std::filesystem::path& path) {
  NpyArray a = read_npy(path);  // NpyError is an InputError
  const auto& s = a.shape;
  const bool ok = (s.size() == 2) || (s.size() == 3 && s[2] == 1);
  if (!ok) {
    std::string shape;
    for (auto d : s) shape += (shape.empty() ? "" : "x") + std::to_string(d);
    throw InputError(path.string() + ": depth .npy must be HxW or HxWx1, found shape (" + shape +
                     ")");
  }
  DepthImage img;
  img.height = static_cast<int>(s[0]);
  img.width = static_cast<int>(s[1]);
  img.depth_m = std::move(a.data);
  return img;
}

DepthImage from_opencv(const std::filesystem::path& path, const DepthReadOptions& options) {
  cv::Mat m;
  try {
    m = cv::imread(path.string(), cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  } catch (const cv::Exception& e) {
    throw InputError(path.string() + ": cannot decode image (" + e.msg + ")");
  }
  if (m.empty()) throw InputError(path.string() + ": cannot read image (unsupported or corrupt)");
  if (m.channels() != 1) {
    throw InputError(path.string() + ": depth image must have one channel, found " +
                     std::to_string(m.channels()));
  }
  cv::Mat metres;
  switch (m.depth()) {
    case CV_32F:
      metres = m;
      break;
    case CV_64F:
      m.convertTo(metres, CV_32F);
      break;
    case CV_16U:
      m.convertTo(metres, CV_32F, options.png_depth_scale_m);
      break;
    default:
      throw InputError(
          path.string() +
          ": depth image must be float32 metres or 16-bit depth units, found 8-bit or other");
  }
  DepthImage img(metres.cols, metres.rows);
  for (int r = 0; r < metres.rows; ++r) {
    const float* row = metres.ptr<float>(r);
    std::copy(row, row + metres.cols,
              img.depth_m.begin() + static_cast<std::ptrdiff_t>(r) * metres.cols);
  }
  return img;
}

}  // namespace

DepthImage read_depth_image(const std::filesystem::path& path, const DepthReadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path.string() + ": depth file not found");
  if (!(options.png_depth_scale_m > 0.0)) throw InputError("depth scale must be positive");
  const std::string ext = lower_extension(path);
  DepthImage img;
  if (ext == ".npy") {
    img = from_npy(path);
  } else if (ext == ".tif" || ext == ".tiff" || ext == ".png") {
    img = from_opencv(path, options);
  } else {
    throw InputError(path.string() + ": unsupported depth file type '" + ext +
                     "' (expected .tiff, .png or .npy)");
  }
  if (img.empty()) throw InputError(path.string() + ": depth image is empty");
  invalidate_non_positive(img);
  return img;
}

}  // namespace ggtwin
