// The model the project ships (plugins/ggcnn/models/ggcnn_twin.ggcnn, trained in the twin;
// README "The shipped model") is in the repository, small, and a whole GG-CNN.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "ggcnn/architectures.h"
#include "ggcnn/model_file.h"

namespace ggcnn {
namespace {

const std::filesystem::path kShippedModel = std::filesystem::path(GGTWIN_TEST_SOURCE_DIR) / ".." /
                                            "plugins" / "ggcnn" / "models" / "ggcnn_twin.ggcnn";

TEST(ShippedModel, LoadsAsAGgcnnOf62420ParametersUnder1MB) {
  ASSERT_TRUE(std::filesystem::exists(kShippedModel)) << kShippedModel;
  EXPECT_LT(std::filesystem::file_size(kShippedModel), 1000u * 1000u);
  const NetworkModel m = read_model_file(kShippedModel);
  EXPECT_EQ(m.architecture, Architecture::ggcnn);
  EXPECT_EQ(m.parameter_count(), 62420);
  EXPECT_EQ(m.input_size, 300);
  // Trained, not a fresh initialisation: every bias of a fresh model is zero.
  double bias_abs = 0.0;
  for (const Layer& l : m.trunk) {
    for (const float b : l.bias) bias_abs += std::abs(b);
  }
  EXPECT_GT(bias_abs, 0.1);
}

}  // namespace
}  // namespace ggcnn
