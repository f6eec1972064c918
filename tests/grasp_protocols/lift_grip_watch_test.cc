// The grip watch tells a drop after part of the lift from a grasp that never held.
#include "ggtwin/sim/lift_grip_watch.h"

#include <gtest/gtest.h>

namespace {

using ggtwin::sim::LiftGripWatch;

TEST(LiftGripWatch, RecordsHowHighTheGripHeldBeforeItWasLost) {
  LiftGripWatch w;
  w.start(0.01);
  for (int i = 0; i <= 20; ++i) w.update(0.01 + 0.01 * i, true, 19.0);  // held to 20 cm
  EXPECT_TRUE(w.gripping());
  w.update(0.22, true, 0.3);   // a touch, no squeeze
  w.update(0.23, false, 0.0);  // fallen out
  EXPECT_FALSE(w.gripping());
  EXPECT_NEAR(w.held_to_m(), 0.20, 1e-12);
}

TEST(LiftGripWatch, ReadsZeroWhereTheFingersNeverGripped) {
  LiftGripWatch w;
  w.start(0.01);
  for (int i = 0; i <= 20; ++i) w.update(0.01 + 0.01 * i, i % 2 == 0, 1.0);  // brushes only
  EXPECT_EQ(w.held_to_m(), 0.0);
  EXPECT_FALSE(w.gripping());
}

TEST(LiftGripWatch, IgnoresUpdatesBeforeTheLiftStarts) {
  LiftGripWatch w;
  w.update(0.30, true, 20.0);  // the close, before the lift
  EXPECT_EQ(w.held_to_m(), 0.0);
  w.start(0.30);
  w.update(0.35, true, 20.0);
  EXPECT_NEAR(w.held_to_m(), 0.05, 1e-12);
}

}  // namespace
