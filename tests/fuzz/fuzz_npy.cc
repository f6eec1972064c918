// read_npy on arbitrary bytes: a header's shape, type and sizes are checked before any
// allocation, so a claim of 10^12 elements is refused, not allocated.
#include "fuzz_input.h"
#include "ggtwin/npy.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ggtwin::fuzz::write_input(data, size, ".npy");
  ggtwin::fuzz::expect_refusal_or_success([&] {
    const ggtwin::NpyArray a = ggtwin::read_npy(file);
    if (static_cast<std::int64_t>(a.data.size()) != a.element_count()) std::abort();
  });
  return 0;
}
