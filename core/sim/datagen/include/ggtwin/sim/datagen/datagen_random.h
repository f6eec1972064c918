// Deterministic randomness for dataset generation: every image draws from its own
// generator seeded by splitmix64 of (dataset seed, image index) only, so an image is the
// same whichever thread makes it and whatever else was generated before. Uniform draws
// come from the raw 64-bit output (not <random>'s distributions, whose algorithms differ
// between standard libraries).
#pragma once

#include <cstdint>
#include <random>

namespace ggtwin::sim::datagen {

// One splitmix64 step (Steele, Lea and Flood 2014): a well-mixed 64-bit hash.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// The seed of image `index` of a dataset generated with `seed`.
constexpr std::uint64_t image_seed(std::uint64_t seed, std::uint64_t index) {
  return splitmix64(splitmix64(seed) ^ splitmix64(index + 0x5851F42D4C957F2DULL));
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  std::uint64_t next() { return engine_(); }
  // A sub-seed for an independent stream (e.g. the object drop, the camera noise).
  std::uint64_t fork() { return splitmix64(engine_()); }
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // An integer in [lo, hi].
  int uniform_int(int lo, int hi) {
    const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<int>(engine_() % span);
  }
  bool chance(double p) { return uniform01() < p; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace ggtwin::sim::datagen
