// The ggcnn detector's centring (centre_on_depth, on by default): on a 66 mm ball seen
// from the side by the twin's camera, the shipped model's best grasp ends up within a
// few millimetres of the ball's centre along its closing axis; a frame whose camera does
// not look down at the table (70 degrees off the vertical; or no pose at all, the identity
// `ggtwin detect` passes) keeps the network's own grasps. Grasps too wide for the fingers
// go last, the fingers of the hand the rig gives the detector. On the household marker,
// seen from the open loop's height, the best grasp
// closes across it (align_to_narrowest) with both pads on it. On the household cable's
// coil, the best grasp's fingers come down clear of it (check_finger_clearance).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "ggtwin/error.h"
#include "ggtwin/grasp_detector.h"
#include "ggtwin/grasp_servo.h"
#include "ggtwin/plugin_registry.h"
#include "ggtwin/sim/bullet_world.h"
#include "ggtwin/sim/datagen/grasp_candidates.h"
#include "ggtwin/sim/datagen/image_generator.h"
#include "ggtwin/sim/grasp_collision.h"
#include "ggtwin/sim/object_manifest.h"
#include "ggtwin/sim/render_depth.h"
#include "ggtwin/sim/render_mesh.h"
#include "ggtwin/sim/robot_model.h"
#include "ggtwin/sim/sr300_model.h"
#include "test_box.h"

namespace ggtwin {
namespace {

std::shared_ptr<GraspDetector> ggcnn(const std::string& yaml,
                                     std::optional<GripperGeometry> hand = std::nullopt) {
  static const PluginRegistry registry = PluginRegistry::discover();
  const auto* p = registry.find("ggcnn");
  if (p == nullptr) throw std::runtime_error("ggcnn plugin not found");
  auto d = std::dynamic_pointer_cast<GraspDetector>(p->create());
  PluginContext ctx;
  ctx.role = "detector";
  ctx.params = Params::from_yaml(yaml, "detector_centring_test.yaml");
  ctx.hand = hand;
  d->configure(ctx);
  return d;
}

// What the simulated SR300 sees of `world` from T_base_camera (ray cast, imperfections on).
DepthFrame render_frame(sim::BulletWorld& world, const Eigen::Isometry3d& T_base_camera) {
  DepthFrame f;
  f.T_base_camera = T_base_camera;
  f.intrinsics = sr300_intrinsics(640, 480);
  sim::DepthRendererOptions ro;
  ro.backend = "raycast";
  sim::RenderMeshCache cache;
  const sim::RenderedDepth clean = sim::make_depth_renderer(ro)->render(
      sim::collect_render_scene(world, cache), f.intrinsics, f.T_base_camera);
  f.image = sim::apply_sr300_model(clean, f.intrinsics, sim::Sr300Options{}, 5, 0);
  return f;
}

// The wrist camera's start pose: 400 mm up, tilted 14 degrees.
Eigen::Isometry3d start_view() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI + 0.2443, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.45, -0.037, 0.40);
  return T;
}

struct BallView {
  DepthFrame frame;
  Eigen::Vector3d centre_m;
};

// The household ball on the table, seen from T_base_camera; by default 130 mm to the
// side of the wrist camera's view axis at the start pose.
BallView ball_view(const std::optional<Eigen::Isometry3d>& T_base_camera = std::nullopt) {
  sim::BulletWorld world;
  BallView v;
  v.centre_m = Eigen::Vector3d(0.45, 0.09, world.table_top_z_m() + 0.033);
  Eigen::Isometry3d T_base_ball = Eigen::Isometry3d::Identity();
  T_base_ball.translation() = v.centre_m;
  world.add_object(
      sim::load_object_manifest(sim::default_objects_dir() / "household.yaml").get("ball"),
      T_base_ball);
  v.frame = render_frame(world, T_base_camera.value_or(start_view()));
  return v;
}

double along_closing_axis_m(const WorldGrasp& g, const Eigen::Vector3d& centre_m) {
  const Eigen::Vector3d axis(std::cos(g.angle_rad), std::sin(g.angle_rad), 0.0);
  return (g.position_m - centre_m).dot(axis);
}

TEST(DetectorCentring, PutsTheBestGraspOnABallWithinMillimetresOfItsCentre) {
  const BallView v = ball_view();
  const Detection off = ggcnn("{centre_on_depth: false}")->detect(v.frame);
  const Detection on = ggcnn("{}")->detect(v.frame);
  ASSERT_FALSE(off.world_grasps.empty());
  ASSERT_FALSE(on.world_grasps.empty());
  const WorldGrasp& raw = off.world_grasps.front();
  const WorldGrasp& centred = on.world_grasps.front();
  // Both on the ball.
  EXPECT_LT((raw.position_m - v.centre_m).head<2>().norm(), 0.033);
  EXPECT_LT((centred.position_m - v.centre_m).head<2>().norm(), 0.033);
  std::printf("along the closing axis from the ball's centre: %.1f mm raw, %.1f mm centred\n",
              1000 * along_closing_axis_m(raw, v.centre_m),
              1000 * along_closing_axis_m(centred, v.centre_m));
  EXPECT_LT(std::abs(along_closing_axis_m(centred, v.centre_m)), 0.004);
  EXPECT_GE(centred.width_m, 0.055);  // the ball's extent, at least
  EXPECT_DOUBLE_EQ(centred.angle_rad, raw.angle_rad);
}

// The default detector gives exactly the grasps of one without centring.
void expect_centring_leaves_alone(const DepthFrame& frame) {
  const Detection off = ggcnn("{centre_on_depth: false}")->detect(frame);
  const Detection on = ggcnn("{}")->detect(frame);
  // Two empty detections would agree: the ball must give the network something.
  ASSERT_FALSE(off.image_grasps.empty()) << "no grasp on the ball: nothing to compare";
  ASSERT_EQ(on.image_grasps.size(), off.image_grasps.size());
  for (std::size_t i = 0; i < on.image_grasps.size(); ++i) {
    EXPECT_EQ(on.image_grasps[i].u_px, off.image_grasps[i].u_px);
    EXPECT_EQ(on.image_grasps[i].v_px, off.image_grasps[i].v_px);
    EXPECT_EQ(on.world_grasps[i].position_m, off.world_grasps[i].position_m);
    ASSERT_EQ(on.checks.size(), on.image_grasps.size());
    EXPECT_EQ(on.checks[i].verdict, GraspVerdict::unchecked)
        << "a grasp checked on a frame it cannot judge";
  }
}

// The ball seen from 350 mm at 70 degrees off the vertical: a pose the right way up,
// but not a camera looking down at a table (the guard is at 60 degrees), so centring
// stays out of it.
TEST(DetectorCentring, LeavesAFrameNotLookingDownAsTheNetworkSawIt) {
  const double tilt = 70.0 * M_PI / 180.0;
  const Eigen::Vector3d z(0.0, std::sin(tilt), -std::cos(tilt));  // optical axis
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
  T_base_camera.linear().col(0) = x;
  T_base_camera.linear().col(1) = z.cross(x);
  T_base_camera.linear().col(2) = z;
  const Eigen::Vector3d ball_m = ball_view().centre_m;
  T_base_camera.translation() = ball_m - 0.35 * z;
  const BallView v = ball_view(T_base_camera);
  expect_centring_leaves_alone(v.frame);
}

TEST(DetectorCentring, LeavesAFrameWithoutAPoseAsTheNetworkSawIt) {
  BallView v = ball_view();
  v.frame.T_base_camera = Eigen::Isometry3d::Identity();
  expect_centring_leaves_alone(v.frame);
}

// A 120 mm slab beside a 30 mm block, seen from straight above: every grasp on the slab
// is too wide for the 70 mm fingers and must come after every grasp that fits.
TEST(DetectorCentring, PutsGraspsTooWideForTheFingersLast) {
  sim::BulletWorld world;
  const double table_z = world.table_top_z_m();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.42, -0.03, table_z + 0.02);
  world.add_object(test::box({0.12, 0.12, 0.04}), T);
  T.translation() = Eigen::Vector3d(0.50, 0.07, table_z + 0.02);
  world.add_object(test::box({0.03, 0.05, 0.04}), T);
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
  T_base_camera.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  T_base_camera.translation() = Eigen::Vector3d(0.45, 0.0, table_z + 0.40);
  const DepthFrame frame = render_frame(world, T_base_camera);
  auto on_slab = [](const WorldGrasp& g) {
    return std::abs(g.position_m.x() - 0.42) < 0.05 && std::abs(g.position_m.y() + 0.03) < 0.05;
  };
  const Detection off =
      ggcnn("{top_k: 8, demote_too_wide: false, check_finger_clearance: false}")->detect(frame);
  const Detection on = ggcnn("{top_k: 8, check_finger_clearance: false}")->detect(frame);
  int slab_before_block = 0;
  for (std::size_t i = 0; i + 1 < off.world_grasps.size(); ++i)
    if (on_slab(off.world_grasps[i]) && !on_slab(off.world_grasps[i + 1])) ++slab_before_block;
  ASSERT_GT(slab_before_block, 0) << "the network ranked the block first anyway: no test";
  ASSERT_EQ(on.world_grasps.size(), off.world_grasps.size());
  bool seen_slab = false;
  for (const WorldGrasp& g : on.world_grasps) {
    if (on_slab(g)) seen_slab = true;
    EXPECT_FALSE(seen_slab && !on_slab(g)) << "a grasp that fits comes after one on the slab";
  }
  // Each grasp says why it went where it did.
  ASSERT_EQ(on.checks.size(), on.world_grasps.size());
  for (std::size_t i = 0; i < on.world_grasps.size(); ++i) {
    if (on_slab(on.world_grasps[i]))
      EXPECT_EQ(on.checks[i].verdict, GraspVerdict::too_wide) << "grasp " << i;
    else
      EXPECT_NE(on.checks[i].verdict, GraspVerdict::too_wide) << "grasp " << i;
  }
}

// The same slab under a hand that opens 200 mm: the detector plans for the rig's
// gripper, so no grasp on it is too wide any more.
TEST(DetectorCentring, PlansForTheHandTheRigGivesIt) {
  sim::BulletWorld world;
  const double table_z = world.table_top_z_m();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, table_z + 0.02);
  world.add_object(test::box({0.12, 0.12, 0.04}), T);
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
  T_base_camera.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  T_base_camera.translation() = Eigen::Vector3d(0.45, 0.0, table_z + 0.40);
  const DepthFrame frame = render_frame(world, T_base_camera);
  auto too_wide = [](const Detection& d) {
    int n = 0;
    for (const GraspCheck& c : d.checks) n += c.verdict == GraspVerdict::too_wide ? 1 : 0;
    return n;
  };
  const char* yaml = "{top_k: 8, check_finger_clearance: false}";
  const Detection kg2 = ggcnn(yaml)->detect(frame);
  ASSERT_GT(too_wide(kg2), 0) << "no grasp was too wide for the KG-2: no test";
  GripperGeometry wide = kKg2Geometry;
  wide.max_opening_m = 0.2;
  const Detection wide_hand = ggcnn(yaml, wide)->detect(frame);
  ASSERT_FALSE(wide_hand.checks.empty());
  EXPECT_EQ(too_wide(wide_hand), 0);
}

// The household marker lying at 30 degrees in the middle of the open loop's view
// (350 mm up, looking straight down), nudged to nine places: the detector's best grasp
// closes across it within 10 degrees (the network's own angle did in 1 of the 9) and
// with both pads on it (17 mm from its ends).
TEST(DetectorAlignment, ClosesAcrossTheMarkerWithThePadsOnIt) {
  const sim::ObjectSpec marker =
      sim::load_object_manifest(sim::default_objects_dir() / "household.yaml").get("marker");
  const double yaw = M_PI / 6;
  int across_raw = 0, across = 0, on_raw = 0, on = 0, n = 0;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      sim::BulletWorld world;
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      T.translation() = Eigen::Vector3d(0.45 + 0.03 * i, 0.03 * j, world.table_top_z_m() + 0.0095);
      world.add_object(marker, T);
      world.settle(1.0);
      const Eigen::Isometry3d T_base_marker = world.objects().front().T_base_object;
      const Eigen::Vector3d axis = T_base_marker.linear().col(0);
      Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
      T_base_camera.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;
      T_base_camera.translation() = Eigen::Vector3d(0.45, 0.0, world.table_top_z_m() + 0.35);
      const DepthFrame frame = render_frame(world, T_base_camera);
      const auto judge = [&](const WorldGrasp& g, int& across_count, int& on_count) {
        const Eigen::Vector3d closing(std::cos(g.angle_rad), std::sin(g.angle_rad), 0.0);
        const double off_deg = std::asin(std::min(1.0, std::abs(closing.dot(axis)))) * 180 / M_PI;
        across_count += off_deg < 10.0;
        // From the manifest origin the marker spans -60..+73 mm of its x axis (the cap's
        // end); 1 mm of slack for the grid's pixels.
        const double along = (g.position_m - T_base_marker.translation()).dot(axis);
        on_count += along > -0.060 + 0.016 && along < 0.073 - 0.016;
      };
      const Detection raw =
          ggcnn("{align_to_narrowest: false, shift_off_tips: false}")->detect(frame);
      const Detection det = ggcnn("{}")->detect(frame);
      ASSERT_FALSE(raw.world_grasps.empty());
      ASSERT_FALSE(det.world_grasps.empty());
      judge(raw.world_grasps.front(), across_raw, on_raw);
      judge(det.world_grasps.front(), across, on);
      ++n;
    }
  }
  std::printf("across the marker: %d of %d (network's angle %d); pads on it: %d (%d)\n", across, n,
              across_raw, on, on_raw);
  ASSERT_LT(across_raw, n) << "the network closed across the marker anyway: no test";
  EXPECT_GE(across, n - 1);
  EXPECT_EQ(on, n);
}

// The household cable, a 16 mm coil (a ring 60-80 mm across), dropped at nine places in
// the open loop's view: the detector's best grasp, at the controllers' depth and opening,
// comes down with both fingers clear of it (FCL, the robot's finger boxes) at least twice
// as often as without the clearance check, centring over the table.
TEST(DetectorClearance, PutsGraspsWithAFingerOnTheCoilLast) {
  const sim::ObjectSpec cable =
      sim::load_object_manifest(sim::default_objects_dir() / "household.yaml").get("cable");
  static const sim::RobotModel mico =
      sim::RobotModel::from_urdf_file(sim::datagen::default_robot_urdf());
  int hits_unchecked = 0, hits = 0, n = 0;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      sim::BulletWorld world;
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() =
          Eigen::AngleAxisd(0.7 * (3 * i + j), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      T.translation() = Eigen::Vector3d(0.45 + 0.03 * i, 0.03 * j, world.table_top_z_m() + 0.009);
      world.add_object(cable, T);
      world.settle(1.0);
      Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
      T_base_camera.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;
      T_base_camera.translation() = Eigen::Vector3d(0.45, 0.0, world.table_top_z_m() + 0.35);
      const DepthFrame frame = render_frame(world, T_base_camera);
      sim::GraspCollisionChecker checker(mico);
      checker.add_world(world, false);  // the tips may brush the table; the coil is the test
      const auto finger_hits = [&](const Detection& d) {
        EXPECT_FALSE(d.world_grasps.empty());
        if (d.world_grasps.empty()) return 0;
        const WorldGrasp& g = d.world_grasps.front();
        const Eigen::Vector3d tool =
            grasp_goal_position(g.position_m, kDefaultGraspDepth_m, world.table_top_z_m() + 0.006);
        const sim::GraspCollision c =
            checker.check_approach(sim::datagen::vertical_tool_pose(tool, g.angle_rad),
                                   std::min(g.width_m + 0.02, 0.07), 0.17);
        return c.collides && c.part.rfind("finger", 0) == 0 ? 1 : 0;
      };
      hits_unchecked += finger_hits(
          ggcnn("{check_finger_clearance: false, centre_above_table: false}")->detect(frame));
      hits += finger_hits(ggcnn("{}")->detect(frame));
      ++n;
    }
  }
  std::printf("a finger on the coil: %d of %d (unchecked %d)\n", hits, n, hits_unchecked);
  ASSERT_GE(hits_unchecked, 2) << "the network's grasps cleared the coil anyway: no test";
  EXPECT_LE(hits, hits_unchecked / 2);
}

// A 25 mm block standing on a 12 mm slab (a step, as part1's), seen from above: a finger
// beside the block comes down on the slab, above its tip. With 15 mm of block above where
// it stops such a grasp passed by the grip leniency; across an object this narrow the
// leniency no longer holds (clearance_lenient_min_extent_m, 50 mm).
TEST(DetectorClearance, FlagsAFingerOnAStepBesideANarrowObject) {
  sim::BulletWorld world;
  const double table_z = world.table_top_z_m();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, table_z + 0.006);
  world.add_object(test::box({0.09, 0.09, 0.012}), T);
  T.translation() = Eigen::Vector3d(0.45, 0.0, table_z + 0.012 + 0.0225);
  world.add_object(test::box({0.025, 0.06, 0.045}), T);
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
  T_base_camera.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  T_base_camera.translation() = Eigen::Vector3d(0.45, 0.0, table_z + 0.35);
  const DepthFrame frame = render_frame(world, T_base_camera);
  // Grasps across the block with something under a finger above its tip.
  const auto on_step = [](const GraspCheck& c) {
    return c.object_extent_m < 0.05 && c.finger_excess_m > 0.003 && c.finger_grip_m >= 0.015;
  };
  const Detection lenient = ggcnn("{top_k: 16, clearance_lenient_min_extent_m: 0}")->detect(frame);
  const Detection strict = ggcnn("{top_k: 16}")->detect(frame);
  int passed = 0, flagged = 0, n = 0;
  for (const GraspCheck& c : lenient.checks)
    passed += on_step(c) && c.verdict == GraspVerdict::fits;
  for (const GraspCheck& c : strict.checks) {
    if (!on_step(c)) continue;
    ++n;
    flagged += c.verdict == GraspVerdict::finger_blocked;
  }
  std::printf("on the step: %d passed leniently; %d of %d flagged\n", passed, flagged, n);
  ASSERT_GT(passed, 0) << "no grasp put a finger on the step: no test";
  EXPECT_EQ(flagged, n);
  EXPECT_GT(n, 0);
  EXPECT_THROW(ggcnn("{clearance_lenient_min_extent_m: -0.01}"), InputError);
}

TEST(DetectorCentring, RefusesBadLimits) {
  EXPECT_THROW(ggcnn("{centre_max_extent_m: 0}"), InputError);
  EXPECT_THROW(ggcnn("{centre_max_shift_m: -0.01}"), InputError);
  EXPECT_THROW(ggcnn("{align_search_deg: 120}"), InputError);
  EXPECT_THROW(ggcnn("{align_step_deg: 0}"), InputError);
  EXPECT_THROW(ggcnn("{align_min_gain_fraction: 1}"), InputError);
  EXPECT_THROW(ggcnn("{tip_margin_m: -0.001}"), InputError);
  EXPECT_THROW(ggcnn("{object_min_height_m: -1}"), InputError);
  EXPECT_THROW(ggcnn("{centre_grasp_depth_m: -0.01}"), InputError);
  EXPECT_THROW(ggcnn("{plateau_fraction: 1.0}"), InputError);
  EXPECT_THROW(ggcnn("{clearance_grasp_depth_m: -0.01}"), InputError);
  EXPECT_THROW(ggcnn("{clearance_min_tool_z_m: .nan}"), InputError);
  EXPECT_THROW(ggcnn("{clearance_width_margin_m: -0.01}"), InputError);
  EXPECT_THROW(ggcnn("{clearance_max_opening_m: 0}"), InputError);
  EXPECT_THROW(ggcnn("{clearance_slack_m: -0.001}"), InputError);
  EXPECT_THROW(ggcnn("{clearance_min_grip_m: -0.01}"), InputError);
  EXPECT_THROW(ggcnn("{check_finger_clearance: maybe}"), InputError);
}

}  // namespace
}  // namespace ggtwin
