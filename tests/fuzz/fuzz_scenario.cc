// A scenario file's text: YAML parsing and the scenario's structure (roles, protocol,
// safety map), refused with file:line:column or accepted.
#include <string>

#include "fuzz_input.h"
#include "ggtwin/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ggtwin::fuzz::expect_refusal_or_success(
      [&] { (void)ggtwin::parse_scenario(text, "fuzz_scenario.yaml"); });
  return 0;
}
