// FNV-1a, 64 bits, over a string's bytes: a stable, platform-independent name for a
// text (seeds from labels, content-named files). Not for anything adversarial.
#pragma once

#include <cstdint>
#include <string_view>

namespace ggtwin {

constexpr std::uint64_t fnv1a_64(std::string_view text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return h;
}

}  // namespace ggtwin
