#include "ggtwin/safety_limits.h"

#include <gtest/gtest.h>

#include <random>

#include "ggtwin/error.h"
#include "ggtwin/scenario.h"

namespace ggtwin {
namespace {

SafetyConfig box_config() {
  SafetyConfig c;
  c.max_linear_mps = 0.2;
  c.max_angular_radps = 1.0;
  c.max_axis_linear_mps = 0.15;
  c.max_axis_angular_radps = 0.8;
  c.workspace_base_m =
      Eigen::AlignedBox3d(Eigen::Vector3d(-0.3, -0.3, 0.05), Eigen::Vector3d(0.3, 0.3, 0.6));
  c.lookahead_s = 0.05;
  return c;
}

// Property: whatever is asked (huge, tiny, NaN, anywhere), the output respects every
// speed limit, and stepping it for the lookahead never leaves the box from inside nor
// moves further out from outside.
TEST(SafetyLimits, RandomCommandsNeverExceedTheLimits) {
  const SafetyConfig c = box_config();
  const SafetyLimits limits(c);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> speed(-5.0, 5.0);
  std::uniform_real_distribution<double> where(-0.6, 0.9);
  std::uniform_int_distribution<int> special(0, 20);
  const Eigen::AlignedBox3d& box = *c.workspace_base_m;
  for (int i = 0; i < 100000; ++i) {
    Twist v;
    v.linear_mps =
        Eigen::Vector3d(speed(rng), speed(rng), speed(rng)) * (special(rng) == 0 ? 1e6 : 1.0);
    v.angular_radps = Eigen::Vector3d(speed(rng), speed(rng), speed(rng));
    if (special(rng) == 0) v.linear_mps.x() = std::numeric_limits<double>::quiet_NaN();
    const Eigen::Vector3d p(where(rng), where(rng), where(rng));
    const double period_s = special(rng) == 0 ? 0.2 : 0.01;
    const Twist out = limits.limit(v, p, period_s);
    ASSERT_TRUE(out.linear_mps.allFinite() && out.angular_radps.allFinite());
    ASSERT_LE(out.linear_mps.norm(), c.max_linear_mps + 1e-12);
    ASSERT_LE(out.angular_radps.norm(), c.max_angular_radps + 1e-12);
    ASSERT_LE(out.linear_mps.cwiseAbs().maxCoeff(), c.max_axis_linear_mps + 1e-12);
    ASSERT_LE(out.angular_radps.cwiseAbs().maxCoeff(), c.max_axis_angular_radps + 1e-12);
    const Eigen::Vector3d next = p + out.linear_mps * std::max(c.lookahead_s, period_s);
    for (int a = 0; a < 3; ++a) {
      if (p[a] >= box.min()[a] && p[a] <= box.max()[a]) {
        ASSERT_GE(next[a], box.min()[a] - 1e-9) << "left the box at step " << i;
        ASSERT_LE(next[a], box.max()[a] + 1e-9) << "left the box at step " << i;
      } else {
        // Outside: only back towards the box.
        ASSERT_LE(std::abs(next[a] - std::clamp(next[a], box.min()[a], box.max()[a])),
                  std::abs(p[a] - std::clamp(p[a], box.min()[a], box.max()[a])) + 1e-12);
      }
    }
  }
}

TEST(SafetyLimits, DisarmedPassesOnlyZero) {
  SafetyLimits limits(box_config());
  limits.disarm();
  Twist v;
  v.linear_mps = Eigen::Vector3d(0.05, 0.0, 0.0);
  EXPECT_TRUE(limits.limit(v, Eigen::Vector3d(0, 0, 0.3), 0.01).is_zero());
  limits.arm();
  EXPECT_FALSE(limits.limit(v, Eigen::Vector3d(0, 0, 0.3), 0.01).is_zero());
}

TEST(SafetyLimits, SmallCommandsInsideTheBoxPassUnchanged) {
  const SafetyLimits limits(box_config());
  Twist v;
  v.linear_mps = Eigen::Vector3d(0.01, -0.02, 0.03);
  v.angular_radps = Eigen::Vector3d(0.0, 0.0, 0.3);
  const Twist out = limits.limit(v, Eigen::Vector3d(0, 0, 0.3), 0.01);
  EXPECT_TRUE(out.linear_mps.isApprox(v.linear_mps));
  EXPECT_TRUE(out.angular_radps.isApprox(v.angular_radps));
}

const char* kScenarioHead = "name: t\nprotocol:\n  kind: smoke\n";

TEST(SafetyLimits, ScenarioSafetyMapIsParsedAndChecked) {
  const Scenario s = parse_scenario(std::string(kScenarioHead) +
                                        "safety:\n  max_linear_mps: 0.1\n  armed: false\n"
                                        "  workspace_min_m: [-0.5, -0.5, 0.0]\n"
                                        "  workspace_max_m: [0.5, 0.5, 0.7]\n",
                                    "s.yaml");
  EXPECT_DOUBLE_EQ(s.safety.max_linear_mps, 0.1);
  EXPECT_FALSE(s.safety.armed);
  ASSERT_TRUE(s.safety.workspace_base_m.has_value());
  EXPECT_DOUBLE_EQ(s.safety.workspace_base_m->max().z(), 0.7);
  // No map: defaults, armed (the twin needs no arming).
  EXPECT_TRUE(parse_scenario(kScenarioHead, "s.yaml").safety.armed);
}

TEST(SafetyLimits, BadSafetyMapsAreConfigErrorsWithLocation) {
  const auto message = [](const std::string& safety) {
    try {
      (void)parse_scenario(std::string(kScenarioHead) + "safety:\n" + safety, "s.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("  max_linear_mps: -1\n").find("s.yaml:5:"), std::string::npos);
  EXPECT_NE(message("  max_speed: 1\n").find("unknown key 'max_speed'"), std::string::npos);
  EXPECT_NE(message("  workspace_min_m: [0, 0, 0]\n").find("workspace_max_m"), std::string::npos);
  EXPECT_NE(
      message("  workspace_min_m: [0, 0, 0]\n  workspace_max_m: [1, -1, 1]\n").find("must exceed"),
      std::string::npos);
}

}  // namespace
}  // namespace ggtwin
