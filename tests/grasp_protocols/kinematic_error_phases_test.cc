// The kinematic-error model (paper Sec. VI-D) acts on Cartesian velocity control only:
// the open loop reaches its pre-grasp pose by a position move, free of error, and is
// distorted only during its 170 mm descent straight down, so its tool lands 170 mm x c
// off the grasp; the arm's measured pose, not the commanded one, tells it where it is. Run through
// real plugins (kinematic arm and gripper, recorded depth, the nearest-surface detector, the
// open-loop controller) and the real ControlLoop.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "ggtwin/control_loop.h"
#include "ggtwin/plugin_registry.h"
#include "ggtwin/rig.h"
#include "ggtwin/scenario.h"
#include "ggtwin/sim/kinematic_error.h"
#include "kinematic_box_scene.h"

namespace ggtwin {
namespace {

struct Landing {
  Eigen::Vector3d at_descent_start_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d at_close_m = Eigen::Vector3d::Zero();
};

// A table 0.5 m below the camera with a 60 x 20 px box 50 mm proud of it, right below
// the camera: the grasp is at (0, 0, 0.10) in the base frame, the pre-grasp pose 0.17 m
// above the grasp pose (tool 0.05 m), the tool starting at 0.55 m.
Landing run_open_loop(const Eigen::Matrix3d& I_plus_C,
                      sim::PoseFeedback feedback = sim::PoseFeedback::measured) {
  const std::filesystem::path dir = std::filesystem::path(GGTWIN_TEST_BINARY_DIR) / "tests" /
                                    "scratch" / "kinematic_error_phases";
  std::filesystem::create_directories(dir / "frames");
  test::write_box_scene(dir / "frames" / "000.npy");
  const Scenario sc = parse_scenario(
      std::string("protocol: {kind: smoke}\n") + test::kKinematicBoxRoles, dir / "s.yaml");
  static const PluginRegistry registry = PluginRegistry::discover();
  Rig rig(sc, registry, 1);
  rig.controller().begin_attempt(1);
  ControlLoop loop(rig, 100.0);
  sim::add_kinematic_error(loop, I_plus_C, feedback);
  Landing out;
  std::optional<Eigen::Vector3d> descent_start, close;
  for (int i = 0; i < 3000 && !close; ++i) {
    const CycleReport r = loop.cycle();
    const Eigen::Vector3d p = rig.arm().T_base_tool().translation();
    if (!descent_start && r.command.phase == "descend") descent_start = p;
    if (!close && r.command.phase == "close") close = p;
  }
  EXPECT_TRUE(descent_start && close) << "the open loop never reached its close phase";
  if (descent_start) out.at_descent_start_m = *descent_start;
  if (close) out.at_close_m = *close;
  return out;
}

TEST(KinematicErrorPhases, WithoutErrorTheOpenLoopLandsOnTheGrasp) {
  const Landing l = run_open_loop(Eigen::Matrix3d::Identity());
  EXPECT_NEAR(l.at_close_m.x(), 0.0, 0.004);
  EXPECT_NEAR(l.at_close_m.y(), 0.0, 0.004);
  EXPECT_NEAR(l.at_close_m.z(), 0.05, 0.004);
}

TEST(KinematicErrorPhases, TheMoveToThePreGraspPoseIsFreeOfErrorAndTheDescentCarriesIt) {
  // v_c = v (I + C), v a row vector: c_zx and c_zy leak the descent's z velocity into x
  // and y, c_xz would leak x into z. The move from 0.55 m to the pre-grasp pose (0.33 m
  // down) would drift 33 mm and 22 mm if it were under error.
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(2, 0) = 0.10;
  M(2, 1) = -0.06;
  M(0, 2) = 0.3;
  const Landing l = run_open_loop(M);
  EXPECT_NEAR(l.at_descent_start_m.x(), 0.0, 0.004);
  EXPECT_NEAR(l.at_descent_start_m.y(), 0.0, 0.004);
  EXPECT_NEAR(l.at_descent_start_m.z(), 0.22, 0.004);
  // The descent's 170 mm of z, distorted: 17 mm along -x, 10 mm along +y.
  EXPECT_NEAR(l.at_close_m.x(), -0.017, 0.003);
  EXPECT_NEAR(l.at_close_m.y(), 0.0102, 0.003);
  EXPECT_NEAR(l.at_close_m.z(), 0.05, 0.004);
}

TEST(KinematicErrorPhases, TheDescentEndsAtTheGraspHeightTheArmMeasures) {
  // A z velocity 20 % too fast: a controller integrating its own commands would believe
  // itself 34 mm higher than it is at the end of the descent; the arm's measured pose
  // stops it at the grasp height.
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(2, 2) = 1.2;
  const Landing l = run_open_loop(M);
  EXPECT_NEAR(l.at_close_m.z(), 0.05, 0.004);
  EXPECT_NEAR(l.at_close_m.x(), 0.0, 0.004);
}

TEST(KinematicErrorPhases, ARobotThatBelievesItsCommandsEndsItsDescentOffTheGrasp) {
  // `commanded` feedback: the controller's tool pose follows the undistorted command,
  // so the 20 % fast descent ends where the robot believes it reached 0.05 m: 34 mm low.
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(2, 2) = 1.2;
  const Landing l = run_open_loop(M, sim::PoseFeedback::commanded);
  EXPECT_NEAR(l.at_close_m.z(), 0.05 - 0.2 * 0.17, 0.004);
}

}  // namespace
}  // namespace ggtwin
