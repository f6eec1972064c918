// Independent seeds for the parts of a run: attempt k of a run with seed s gets
// derive_seed(s, k), so its outcome depends on (s, k) only — never on which thread
// ran it or in which order attempts finished.
#pragma once

#include <cstdint>

namespace ggtwin {

// SplitMix64's finaliser: consecutive inputs give statistically independent outputs.
constexpr std::uint64_t mix_seed(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// The seed of stream `index` of `seed` (attempt, image, ...); `salt` separates uses
// (placement vs. controller vs. camera noise) drawn for the same index.
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index,
                                    std::uint64_t salt = 0) {
  return mix_seed(mix_seed(mix_seed(seed) ^ index) ^ salt);
}

}  // namespace ggtwin
