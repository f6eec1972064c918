// Jacquard: *_grasps.txt lines "x;y;angle_deg;opening;jaw" and *_perfect_depth.tiff
// (float32 m) or, when that is absent, *_stereo_depth.tiff (-1 = invalid). The whole
// (square) image is the network's view.
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "dataset_files.h"
#include "ggtwin/dataset/grasp_dataset.h"
#include "ggtwin/dataset/jacquard_files.h"
#include "ggtwin/depth_io.h"
#include "ggtwin/error.h"

namespace ggtwin::dataset {
namespace {

class JacquardDataset final : public GraspDataset {
 public:
  JacquardDataset(std::filesystem::path dir, std::vector<std::filesystem::path> grasp_files)
      : dir_(std::move(dir)), files_(std::move(grasp_files)) {}

  [[nodiscard]] std::string kind() const override { return "jacquard"; }
  [[nodiscard]] std::filesystem::path root() const override { return dir_; }
  [[nodiscard]] std::size_t size() const override { return files_.size(); }
  [[nodiscard]] std::string name(std::size_t i) const override {
    return replace_suffix(at(i), "_grasps.txt", "").filename().string();
  }

  [[nodiscard]] GraspSample load(std::size_t i, int output_size) const override {
    const std::filesystem::path& file = at(i);
    GraspSample s;
    s.positives = read_jacquard_grasps(file);
    const auto perfect = replace_suffix(file, "grasps.txt", "perfect_depth.tiff");
    const auto stereo = replace_suffix(file, "grasps.txt", "stereo_depth.tiff");
    if (std::filesystem::exists(perfect)) {
      s.depth_m = read_depth_image(perfect);
    } else if (std::filesystem::exists(stereo)) {
      s.depth_m = read_depth_image(stereo);
    } else {
      throw InputError(file.string() + ": no depth (" + perfect.filename().string() + ")");
    }
    s.window = centred_crop(s.depth_m, 0, output_size);  // the whole square image
    return s;
  }

 private:
  [[nodiscard]] const std::filesystem::path& at(std::size_t i) const {
    if (i >= files_.size()) throw InputError("jacquard dataset: sample index out of range");
    return files_[i];
  }
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> files_;
};

}  // namespace

std::vector<GraspRectangle> read_jacquard_grasps(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open");
  std::vector<GraspRectangle> rects;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream ss(line);
    double v[5];
    for (double& x : v) {
      std::string field;
      if (!std::getline(ss, field, ';')) {
        throw InputError(path.string() + ":" + std::to_string(line_no) +
                         ": expected x;y;angle_deg;opening;jaw");
      }
      try {
        x = std::stod(field);
      } catch (const std::exception&) {
        throw InputError(path.string() + ":" + std::to_string(line_no) + ": not a number");
      }
    }
    GraspRectangle r;
    r.u_px = v[0];
    r.v_px = v[1];
    // Jacquard's angles are mirrored with respect to ours (v grows downwards).
    r.angle_rad = wrap_grasp_angle(-v[2] * std::numbers::pi / 180.0);
    r.opening_px = v[3];
    r.jaw_px = v[4];
    rects.push_back(r);
  }
  return rects;
}

std::unique_ptr<GraspDataset> open_jacquard_dataset(const std::filesystem::path& dir) {
  auto files = find_files_with_suffix(dir, "_grasps.txt", "jacquard");
  if (files.empty()) {
    throw InputError("jacquard dataset '" + dir.string() + "': no *_grasps.txt files");
  }
  return std::make_unique<JacquardDataset>(dir, std::move(files));
}

}  // namespace ggtwin::dataset
