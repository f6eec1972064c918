#include "ggtwin/dataset/mask_frames.h"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>

#include "ggtwin/depth_io.h"
#include "ggtwin/error.h"

namespace ggtwin::dataset {

namespace fs = std::filesystem;

std::size_t BinaryMask::count() const {
  return static_cast<std::size_t>(std::count(bits.begin(), bits.end(), std::uint8_t{1}));
}

std::string mask_frame_group(const std::string& name) {
  const auto cut = name.find('_');
  return cut == std::string::npos ? name : name.substr(0, cut);
}

std::vector<fs::path> list_mask_frames(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": not a folder of frames");
  std::vector<fs::path> frames;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (e.is_directory() && fs::exists(e.path() / "depth_m.npy")) frames.push_back(e.path());
  }
  if (ec) throw InputError(dir.string() + ": cannot list: " + ec.message());
  if (frames.empty())
    throw InputError(dir.string() +
                     ": no frame folders (each needs depth_m.npy, mask.png, "
                     "intrinsics.json)");
  std::sort(frames.begin(), frames.end());
  return frames;
}

MaskFrame read_mask_frame(const fs::path& frame_dir) {
  MaskFrame f;
  f.name = frame_dir.filename().string();
  f.group = mask_frame_group(f.name);
  const std::string where = "frame " + f.name + ": ";
  for (const char* file : {"depth_m.npy", "mask.png", "intrinsics.json"}) {
    if (!fs::exists(frame_dir / file)) throw InputError(where + "missing " + file);
  }
  try {
    f.depth = read_depth_image(frame_dir / "depth_m.npy");
    f.intrinsics = load_intrinsics_json(frame_dir / "intrinsics.json");
  } catch (const InputError& e) {
    throw InputError(where + e.what());
  }
  const bool any_valid =
      std::any_of(f.depth.depth_m.begin(), f.depth.depth_m.end(), DepthImage::valid);
  if (!any_valid) throw InputError(where + "depth_m.npy has no valid pixel");
  if (f.intrinsics.width != f.depth.width || f.intrinsics.height != f.depth.height) {
    throw InputError(where + "intrinsics.json is for " + std::to_string(f.intrinsics.width) + "x" +
                     std::to_string(f.intrinsics.height) + ", depth_m.npy is " +
                     std::to_string(f.depth.width) + "x" + std::to_string(f.depth.height));
  }
  const cv::Mat m = cv::imread((frame_dir / "mask.png").string(), cv::IMREAD_GRAYSCALE);
  if (m.empty()) throw InputError(where + "mask.png is not a readable image");
  if (m.cols != f.depth.width || m.rows != f.depth.height) {
    throw InputError(where + "mask.png is " + std::to_string(m.cols) + "x" +
                     std::to_string(m.rows) + ", depth_m.npy is " + std::to_string(f.depth.width) +
                     "x" + std::to_string(f.depth.height));
  }
  f.mask = BinaryMask(m.cols, m.rows);
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c) f.mask.set(r, c, m.at<unsigned char>(r, c) != 0);
  if (f.mask.count() == 0) throw InputError(where + "mask.png marks no object pixel");
  return f;
}

}  // namespace ggtwin::dataset
