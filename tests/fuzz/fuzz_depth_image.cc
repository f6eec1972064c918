// read_depth_image on arbitrary bytes, as a 16-bit PNG, a float TIFF or a .npy (the
// first byte picks the suffix, so OpenCV's decoders and the .npy reader are both
// reached): refused with the file named, or a non-empty image of the size it claims.
#include "fuzz_input.h"
#include "ggtwin/depth_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kSuffixes[] = {".png", ".tiff", ".npy"};
  const auto file = ggtwin::fuzz::write_input(data + 1, size - 1, kSuffixes[data[0] % 3]);
  ggtwin::fuzz::expect_refusal_or_success([&] {
    const ggtwin::DepthImage d = ggtwin::read_depth_image(file);
    if (d.empty() || d.depth_m.size() != static_cast<std::size_t>(d.width) * d.height) std::abort();
  });
  return 0;
}
