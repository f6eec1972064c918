#include "ggtwin/wilson_interval.h"

#include <gtest/gtest.h>

namespace ggtwin {
namespace {

TEST(WilsonInterval, MatchesTheClosedFormForPaperCounts) {
  // 110 of 120 (paper, household open loop): Wilson 95 % [0.8534, 0.9541].
  const RateInterval r = wilson_interval(110, 120);
  EXPECT_NEAR(r.rate, 110.0 / 120.0, 1e-12);
  EXPECT_NEAR(r.low, 0.8534, 5e-4);
  EXPECT_NEAR(r.high, 0.9541, 5e-4);
}

TEST(WilsonInterval, StaysInsideZeroOneAtTheEnds) {
  const RateInterval all = wilson_interval(10, 10);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  EXPECT_NEAR(all.low, 0.7225, 5e-4);
  const RateInterval none = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.2775, 5e-4);
  const RateInterval empty = wilson_interval(0, 0);
  EXPECT_DOUBLE_EQ(empty.low, 0.0);
  EXPECT_DOUBLE_EQ(empty.high, 1.0);
}

}  // namespace
}  // namespace ggtwin
