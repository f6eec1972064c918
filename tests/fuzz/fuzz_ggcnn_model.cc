// A .ggcnn model file on arbitrary bytes: refused (unknown magic or version, truncated,
// checksum, inconsistent layers), or a model whose every layer's weights match its shape.
#include "fuzz_input.h"
#include "ggcnn/model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ggtwin::fuzz::write_input(data, size, ".ggcnn");
  ggtwin::fuzz::expect_refusal_or_success([&] {
    const ggcnn::NetworkModel m = ggcnn::read_model_file(file);
    if (m.input_size < 1) std::abort();
  });
  return 0;
}
