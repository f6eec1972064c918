// A legacy PyTorch file (torch.save's pickle stream and raw storages) on arbitrary
// bytes: the pickle interpreter runs only the opcodes and globals the importer knows,
// so a file naming os.system or builtins.eval is refused by name; sizes are checked
// against the bytes present before anything is allocated.
#include "fuzz_input.h"
#include "ggcnn/torch_legacy_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ggtwin::fuzz::write_input(data, size, ".pt");
  ggtwin::fuzz::expect_refusal_or_success([&] {
    for (const auto& t : ggcnn::read_torch_legacy_state_dict(file)) {
      std::int64_t n = 1;
      for (const auto d : t.shape)
        if (d < 0 || __builtin_mul_overflow(n, d, &n)) std::abort();
      if (n != static_cast<std::int64_t>(t.data.size())) std::abort();
    }
  });
  return 0;
}
