// The twin's own datasets (ggtwin_format.h) as a GraspDataset: successful grasps are
// positives, the rest negatives, and the view is the detector's default centred crop, so
// training sees images at the scale the detector will.
#include "ggtwin/dataset/ggtwin_format.h"
#include "ggtwin/dataset/grasp_dataset.h"
#include "ggtwin/error.h"

namespace ggtwin::dataset {
namespace {

constexpr int kDetectorCropPx = 400;  // the ggcnn detector's crop_px default

class GgtwinDataset final : public GraspDataset {
 public:
  GgtwinDataset(std::filesystem::path dir, std::size_t count)
      : dir_(std::move(dir)), count_(count) {}

  [[nodiscard]] std::string kind() const override { return "ggtwin"; }
  [[nodiscard]] std::filesystem::path root() const override { return dir_; }
  [[nodiscard]] std::size_t size() const override { return count_; }
  [[nodiscard]] std::string name(std::size_t i) const override {
    return ggtwin_depth_path(dir_, i).filename().string().substr(0, 6);
  }

  [[nodiscard]] GraspSample load(std::size_t i, int output_size) const override {
    if (i >= count_) throw InputError("ggtwin dataset: sample index out of range");
    GgtwinImage im = read_ggtwin_image(dir_, i);
    GraspSample s;
    s.depth_m = std::move(im.depth_m);
    for (const LabelledGrasp& g : im.grasps)
      (g.success ? s.positives : s.negatives).push_back(g.rect);
    s.window = centred_crop(s.depth_m, kDetectorCropPx, output_size);
    return s;
  }

 private:
  std::filesystem::path dir_;
  std::size_t count_;
};

}  // namespace

std::unique_ptr<GraspDataset> open_ggtwin_dataset(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError("ggtwin dataset '" + dir.string() + "': not a folder");
  }
  const GgtwinManifest m = read_ggtwin_manifest(dir);
  if (m.count == 0) throw InputError("ggtwin dataset '" + dir.string() + "': holds no images");
  return std::make_unique<GgtwinDataset>(dir, m.count);
}

}  // namespace ggtwin::dataset
