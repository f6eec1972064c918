// The Wilson score interval of a success rate: the paper's tables quote 95 %
// intervals, and Wilson's stays inside [0, 1] and behaves at 0 % and 100 %.
#pragma once

#include <cstdint>

namespace ggtwin {

struct RateInterval {
  double rate = 0.0;  // successes / trials (0 for no trials)
  double low = 0.0;
  double high = 0.0;
};

// z = 1.959964 gives 95 %. trials == 0 -> {0, 0, 1}.
RateInterval wilson_interval(std::int64_t successes, std::int64_t trials, double z = 1.959964);

}  // namespace ggtwin
