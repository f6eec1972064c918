// Grasp datasets behind one interface: Cornell, Jacquard and the twin's own format,
// opened from a "KIND:PATH" spec. A sample is a depth image with positive and negative
// grasp rectangles in that image's pixels, plus the square window the network sees.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "ggtwin/dataset/grasp_rectangle.h"
#include "ggtwin/depth_image.h"
#include "ggtwin/depth_preprocess.h"

namespace ggtwin::dataset {

struct GraspSample {
  DepthImage depth_m;
  std::vector<GraspRectangle> positives;  // image pixels
  std::vector<GraspRectangle> negatives;
  // The unaugmented network view (output_size = the network's input size).
  CropWindow window;
};

class GraspDataset {
 public:
  virtual ~GraspDataset();
  [[nodiscard]] virtual std::string kind() const = 0;  // "cornell", "jacquard", "ggtwin"
  [[nodiscard]] virtual std::filesystem::path root() const = 0;
  [[nodiscard]] virtual std::size_t size() const = 0;
  // A stable name of sample i (its file stem), for reports.
  [[nodiscard]] virtual std::string name(std::size_t i) const = 0;
  // Throws InputError when i is out of range or a file is missing or malformed.
  [[nodiscard]] virtual GraspSample load(std::size_t i, int output_size = 300) const = 0;
};

// "cornell:DIR", "jacquard:DIR" or "ggtwin:DIR". Samples are sorted by file path, as the
// reference implementation lists them. Throws InputError for an unknown kind, a missing
// folder, or a dataset without samples.
std::unique_ptr<GraspDataset> open_dataset(const std::string& spec);

std::unique_ptr<GraspDataset> open_cornell_dataset(const std::filesystem::path& dir);
std::unique_ptr<GraspDataset> open_jacquard_dataset(const std::filesystem::path& dir);
std::unique_ptr<GraspDataset> open_ggtwin_dataset(const std::filesystem::path& dir);

// The reference's split rule: of the n samples in sorted order, the first
// floor(train_fraction * n) are training, the rest validation.
struct SplitIndices {
  std::vector<std::size_t> train, val;
};
SplitIndices split_dataset(std::size_t n, double train_fraction = 0.9);
// "all", "train" or "val" of that rule; throws InputError for another name.
std::vector<std::size_t> select_split(std::size_t n, const std::string& split,
                                      double train_fraction = 0.9);

}  // namespace ggtwin::dataset
