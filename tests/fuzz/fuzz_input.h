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
  static const std::filesystem::path p = std::filesystem::temp_directory_path() /
                                         ("ggtwin_fuzz_" + std::to_string(::getpid()) + suffix);
  return p;
}

inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size,
                                         const char* suffix) {
  const auto p = scratch_file(suffix);
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

// Runs `parse`; an InputError is the refusal bad input gets, anything else aborts.
template <class F>
void expect_refusal_or_success(F parse) {
  try {
    parse();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not an InputError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace ggtwin::fuzz
