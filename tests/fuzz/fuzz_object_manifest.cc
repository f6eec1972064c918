// An object manifest's YAML text: refused with file:line:column, or a set of objects
// with positive sizes and masses.
#include <string>

#include "fuzz_input.h"
#include "ggtwin/sim/object_manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const auto base = ggtwin::fuzz::scratch_file("_objects");
  ggtwin::fuzz::expect_refusal_or_success(
      [&] { (void)ggtwin::sim::parse_object_manifest(text, "fuzz_manifest.yaml", base); });
  return 0;
}
