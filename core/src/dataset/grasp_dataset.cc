#include "ggtwin/dataset/grasp_dataset.h"

#include <cmath>

#include "ggtwin/error.h"

namespace ggtwin::dataset {

GraspDataset::~GraspDataset() = default;

std::unique_ptr<GraspDataset> open_dataset(const std::string& spec) {
  const std::size_t colon = spec.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size()) {
    throw InputError("dataset '" + spec +
                     "': expected KIND:PATH with KIND cornell, jacquard or ggtwin");
  }
  const std::string kind = spec.substr(0, colon);
  const std::filesystem::path path = spec.substr(colon + 1);
  if (kind == "cornell") return open_cornell_dataset(path);
  if (kind == "jacquard") return open_jacquard_dataset(path);
  if (kind == "ggtwin") return open_ggtwin_dataset(path);
  throw InputError("dataset '" + spec + "': unknown kind '" + kind +
                   "' (expected cornell, jacquard or ggtwin)");
}

SplitIndices split_dataset(std::size_t n, double train_fraction) {
  if (!(train_fraction >= 0.0 && train_fraction <= 1.0)) {
    throw InputError("train fraction must lie in [0, 1]");
  }
  const auto n_train =
      static_cast<std::size_t>(std::floor(train_fraction * static_cast<double>(n)));
  SplitIndices s;
  for (std::size_t i = 0; i < n; ++i) (i < n_train ? s.train : s.val).push_back(i);
  return s;
}

std::vector<std::size_t> select_split(std::size_t n, const std::string& split,
                                      double train_fraction) {
  if (split == "all") return split_dataset(n, 1.0).train;
  if (split == "train") return split_dataset(n, train_fraction).train;
  if (split == "val") return split_dataset(n, train_fraction).val;
  throw InputError("split '" + split + "': expected all, train or val");
}

}  // namespace ggtwin::dataset
