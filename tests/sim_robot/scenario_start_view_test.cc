// Every shipped twin experiment starts with the whole workspace inside the detector's
// crop. The wrist camera looks 14 deg off the tool axis, so with the tool above the
// workspace centre the image centre lands about 60 mm beyond it, and objects dropped on
// the near quarter of the workspace fell outside the centred 400 px crop (the network
// never saw them and grasped the table instead).
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include "ggtwin/camera_intrinsics.h"
#include "ggtwin/plugin_registry.h"
#include "ggtwin/rig.h"
#include "ggtwin/scenario.h"
#include "ggtwin/sim/physics_world.h"

namespace {

const ggtwin::PluginRegistry& plugins() {
  static const ggtwin::PluginRegistry r = ggtwin::PluginRegistry::discover();
  return r;
}

// The scenario's sim_arm (its start pose) in a bare sim_world. The Rig refers to its
// scenario, so both live together, never moved.
struct ArmRig {
  ggtwin::Scenario scenario;
  std::unique_ptr<ggtwin::Rig> rig;
};

std::unique_ptr<ArmRig> arm_rig_of(const ggtwin::Scenario& scenario) {
  const ggtwin::RoleBinding* arm = scenario.role(ggtwin::PluginKind::arm);
  if (arm == nullptr || arm->plugin != "sim_arm") return nullptr;
  const Eigen::Vector3d start = arm->params.get_vector_opt("start_xyz_m", 3).value();
  std::ostringstream yaml;
  yaml << "protocol: {kind: smoke}\nworld: {plugin: sim_world, placement: none}\n"
       << "arm: {plugin: sim_arm, start_xyz_m: [" << start.x() << ", " << start.y() << ", "
       << start.z() << "]}\n";
  auto out = std::make_unique<ArmRig>();
  out->scenario = ggtwin::parse_scenario(yaml.str(), "start_view.yaml");
  out->rig = std::make_unique<ggtwin::Rig>(out->scenario, plugins(), 1);
  return out;
}

class ScenarioStartView : public ::testing::TestWithParam<const char*> {};

TEST_P(ScenarioStartView, WorkspaceCornersLieInsideTheDetectorCrop) {
  const auto file = std::filesystem::path(GGTWIN_TEST_SOURCE_DIR) / ".." / "apps" / "scenarios" /
                    (std::string(GetParam()) + ".yaml");
  const ggtwin::Scenario scenario = ggtwin::load_scenario(file);
  const auto arm_rig = arm_rig_of(scenario);
  ASSERT_NE(arm_rig, nullptr) << file << " has no sim_arm";
  const auto& rig = arm_rig->rig;
  const auto& world = dynamic_cast<const ggtwin::sim::PhysicsWorld&>(*rig->world());
  const ggtwin::sim::Workspace& ws = world.workspace();
  const double table_z_m = world.table_top_z_m();
  const Eigen::Isometry3d T_camera_base = rig->arm().T_base_camera().inverse();
  const ggtwin::CameraIntrinsics K = ggtwin::sr300_intrinsics();
  // The detector's default crop: 400 px square centred in the 640 x 480 frame.
  const int crop_px = 400;
  const double u0 = (K.width - crop_px) / 2.0, v0 = (K.height - crop_px) / 2.0;
  for (const double sx : {-0.5, 0.5}) {
    for (const double sy : {-0.5, 0.5}) {
      const Eigen::Vector2d xy =
          ws.center_xy_m + Eigen::Vector2d(sx, sy).cwiseProduct(ws.size_xy_m);
      const Eigen::Vector3d p_camera = T_camera_base * Eigen::Vector3d(xy.x(), xy.y(), table_z_m);
      const Eigen::Vector2d uv = K.project(p_camera);
      EXPECT_GT(uv.x(), u0) << "corner " << xy.transpose();
      EXPECT_LT(uv.x(), u0 + crop_px) << "corner " << xy.transpose();
      EXPECT_GT(uv.y(), v0) << "corner " << xy.transpose();
      EXPECT_LT(uv.y(), v0 + crop_px) << "corner " << xy.transpose();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(TwinScenarios, ScenarioStartView,
                         ::testing::Values("static_household", "static_adversarial",
                                           "dynamic_household", "dynamic_adversarial", "clutter",
                                           "dynamic_clutter", "kinematic_error", "paper_demo"));

}  // namespace
