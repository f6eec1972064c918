// Cornell grasping dataset: pcdNNNNcpos.txt / pcdNNNNcneg.txt rectangles (four "x y"
// lines each), depth from pcdNNNNd.tiff or, failing that, the point cloud pcdNNNN.txt.
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "dataset_files.h"
#include "ggtwin/dataset/cornell_files.h"
#include "ggtwin/dataset/grasp_dataset.h"
#include "ggtwin/depth_io.h"
#include "ggtwin/error.h"

namespace ggtwin::dataset {
namespace {

// The reference crops 300 px around the rectangles' centre and feeds it at 300 px.
constexpr int kCornellCropPx = 300;

class CornellDataset final : public GraspDataset {
 public:
  CornellDataset(std::filesystem::path dir, std::vector<std::filesystem::path> cpos)
      : dir_(std::move(dir)), cpos_(std::move(cpos)) {}

  [[nodiscard]] std::string kind() const override { return "cornell"; }
  [[nodiscard]] std::filesystem::path root() const override { return dir_; }
  [[nodiscard]] std::size_t size() const override { return cpos_.size(); }
  [[nodiscard]] std::string name(std::size_t i) const override {
    return replace_suffix(at(i), "cpos.txt", "").filename().string();
  }

  [[nodiscard]] GraspSample load(std::size_t i, int output_size) const override {
    const std::filesystem::path& cpos = at(i);
    GraspSample s;
    s.positives = read_cornell_rectangles(cpos);
    const std::filesystem::path cneg = replace_suffix(cpos, "cpos.txt", "cneg.txt");
    if (std::filesystem::exists(cneg)) s.negatives = read_cornell_rectangles(cneg);
    const std::filesystem::path tiff = replace_suffix(cpos, "cpos.txt", "d.tiff");
    const std::filesystem::path cloud = replace_suffix(cpos, "cpos.txt", ".txt");
    if (std::filesystem::exists(tiff)) {
      s.depth_m = read_depth_image(tiff);
    } else if (std::filesystem::exists(cloud)) {
      s.depth_m = read_cornell_point_cloud(cloud);
    } else {
      throw InputError(cpos.string() + ": no depth (" + tiff.filename().string() + " or " +
                       cloud.filename().string() + ")");
    }
    s.window = cornell_window(s.depth_m, s.positives, output_size);
    return s;
  }

 private:
  [[nodiscard]] const std::filesystem::path& at(std::size_t i) const {
    if (i >= cpos_.size()) throw InputError("cornell dataset: sample index out of range");
    return cpos_[i];
  }
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> cpos_;
};

}  // namespace

std::vector<GraspRectangle> read_cornell_rectangles(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open");
  std::vector<GraspRectangle> rects;
  std::array<Eigen::Vector2d, 4> corners;
  int corner = 0;
  bool all_finite = true;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream ss(line);
    std::string xs, ys;
    if (!(ss >> xs >> ys)) {
      throw InputError(path.string() + ":" + std::to_string(line_no) + ": expected 'x y'");
    }
    double x = 0, y = 0;
    try {
      x = std::stod(xs);
      y = std::stod(ys);
    } catch (const std::exception&) {
      throw InputError(path.string() + ":" + std::to_string(line_no) + ": not a number");
    }
    if (!std::isfinite(x) || !std::isfinite(y)) all_finite = false;
    corners[static_cast<std::size_t>(corner)] = Eigen::Vector2d(x, y);
    if (++corner == 4) {
      // Rectangles with NaN corners are skipped, as in the reference.
      if (all_finite) rects.push_back(GraspRectangle::from_corners(corners));
      corner = 0;
      all_finite = true;
    }
  }
  if (corner != 0) throw InputError(path.string() + ": line count is not a multiple of 4");
  return rects;
}

DepthImage read_cornell_point_cloud(const std::filesystem::path& path, int width_px,
                                    int height_px) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open");
  DepthImage image(width_px, height_px, std::numeric_limits<float>::quiet_NaN());
  const long pixels = static_cast<long>(width_px) * height_px;
  std::string line;
  std::vector<std::string> tok;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    tok.clear();
    for (std::string t; ss >> t;) tok.push_back(t);
    if (tok.size() != 5) continue;  // header lines and others: not a point
    double x = 0, y = 0, z = 0;
    long index = 0;
    try {
      std::size_t used = 0;
      x = std::stod(tok[0], &used);
      if (used != tok[0].size()) continue;
      y = std::stod(tok[1]);
      z = std::stod(tok[2]);
      index = std::stol(tok[4]);
    } catch (const std::exception&) {
      continue;
    }
    if (index < 0 || index >= pixels) continue;
    // The reference stores the distance |(x, y, z)| (millimetres in the files).
    const double d_m = std::sqrt(x * x + y * y + z * z) / 1000.0;
    image.at(static_cast<int>(index / width_px), static_cast<int>(index % width_px)) =
        d_m > 0.0 ? static_cast<float>(d_m) : std::numeric_limits<float>::quiet_NaN();
  }
  bool any = false;
  for (const float d : image.depth_m) any = any || DepthImage::valid(d);
  if (!any) throw InputError(path.string() + ": no points in the point cloud");
  return image;
}

CropWindow cornell_window(const DepthImage& depth, const std::vector<GraspRectangle>& positives,
                          int output_size) {
  double su = 0, sv = 0;
  int n = 0;
  for (const GraspRectangle& r : positives) {
    for (const Eigen::Vector2d& c : r.corners()) {
      su += c.x();
      sv += c.y();
      ++n;
    }
  }
  if (n == 0) return centred_crop(depth, kCornellCropPx, output_size);
  return crop_around(depth, sv / n, su / n, kCornellCropPx, output_size);
}

std::unique_ptr<GraspDataset> open_cornell_dataset(const std::filesystem::path& dir) {
  auto files = find_files_with_suffix(dir, "cpos.txt", "cornell");
  if (files.empty()) {
    throw InputError("cornell dataset '" + dir.string() + "': no pcd*cpos.txt files");
  }
  return std::make_unique<CornellDataset>(dir, std::move(files));
}

}  // namespace ggtwin::dataset
