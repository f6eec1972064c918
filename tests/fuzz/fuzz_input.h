// What every fuzz harness shares: bad input may be refused with an InputError (the
// CLI's exit 2, one line); any other exception, or a crash, is a finding. Parsers that
// take a path read the input from a scratch file of this process.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "ggtwin/error.h"

namespace ggtwin::fuzz {

inline std::filesystem::path scratch_file(const char* suffix) {
  return std::filesystem::temp_directory_path() /
         ("ggtwin_fuzz_" + std::to_string(::getpid()) + suffix);
}

inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size,
                                         const char* suffix) {
  const auto p = scratch_file(suffix);
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

// Runs `parse`; an InputError is the refusal bad input gets, anything else aborts.
// With GGTWIN_FUZZ_SHOW set, says what became of each input (for checking seeds).
template <class F>
void expect_refusal_or_success(F parse) {
  static const bool show = std::getenv("GGTWIN_FUZZ_SHOW") != nullptr;
  try {
    parse();
    if (show) std::fprintf(stderr, "accepted\n");
  } catch (const InputError& e) {
    if (show) std::fprintf(stderr, "refused: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not an InputError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace ggtwin::fuzz
