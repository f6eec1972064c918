// kinova_arm and kinova_gripper through a fake Kinova USB API that integrates the
// velocity points it is sent.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "fake_kinova_stats.h"
#include "ggtwin/arm.h"
#include "ggtwin/error.h"
#include "ggtwin/gripper.h"
#include "hw_test_util.h"
#include "support/arm_until_stopped.h"

namespace ggtwin {
namespace {

using test::PluginUnderTest;
using test::ScopedEnv;

// The fake as the plugins see it (dlopen of the same file gives the same instance).
class FakeKinova {
 public:
  FakeKinova() : handle_(dlopen(GGTWIN_FAKE_KINOVA, RTLD_NOW | RTLD_LOCAL)) {
    if (handle_ == nullptr) throw std::runtime_error(dlerror());
    stats_ = reinterpret_cast<FakeKinovaStats (*)()>(dlsym(handle_, "fake_kinova_stats"));
  }
  FakeKinova(const FakeKinova&) = delete;
  FakeKinova& operator=(const FakeKinova&) = delete;
  ~FakeKinova() { dlclose(handle_); }
  [[nodiscard]] FakeKinovaStats stats() const { return stats_(); }

 private:
  void* handle_;
  FakeKinovaStats (*stats_)() = nullptr;
};

std::string arm_config(bool armed, const std::string& library = GGTWIN_FAKE_KINOVA) {
  return "library: " + library + "\narmed: " + (armed ? "true" : "false") + "\n";
}

// Waits (generously) until `done` holds.
template <class F>
bool eventually(F done, double timeout_s = 10.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

Twist forward(double vx) {
  Twist v;
  v.linear_mps = Eigen::Vector3d(vx, 0.0, 0.0);
  return v;
}

TEST(KinovaArm, MovesUnderVelocityCommandsAndTheWatchdogZeroesAStoppedStream) {
  FakeKinova fake;
  PluginUnderTest arm("kinova_arm", PluginKind::arm);
  arm.configure(arm_config(true));
  arm.managed->activate();
  auto& a = arm.as<Arm>();
  EXPECT_EQ(fake.stats().cartesian_control, 1);
  const double x0 = a.T_base_tool().translation().x();
  EXPECT_NEAR(a.T_base_tool().translation().z(), 0.4, 1e-6);
  // Tool z points down (ThetaX = pi): the Kinova pose is read as X-Y-Z Euler.
  EXPECT_NEAR(a.T_base_tool().linear()(2, 2), -1.0, 1e-6);
  // A control loop at ~100 Hz for a while.
  for (int i = 0; i < 30; ++i) {
    a.command_twist(forward(0.1));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(eventually([&] { return fake.stats().nonzero_points > 0; }));
  // The stream stops: the watchdog keeps sending, zeros only, at its own rate.
  ASSERT_TRUE(eventually([&] { return fake.stats().points_since_last_nonzero >= 10; }));
  const FakeKinovaStats s = fake.stats();
  EXPECT_EQ(s.last_velocity[0], 0.0f);
  EXPECT_GT(s.pose[0], x0);
  EXPECT_TRUE(eventually([&] { return a.T_base_tool().translation().x() > x0; }));
  // One command, then silence: it is sent while fresh (50 ms at 100 Hz is ~5 points),
  // at least once, and then only zeros.
  const long before = fake.stats().nonzero_points;
  a.command_twist(forward(0.1));
  ASSERT_TRUE(eventually([&] { return fake.stats().nonzero_points > before; }));
  ASSERT_TRUE(eventually([&] { return fake.stats().points_since_last_nonzero >= 10; }));
  EXPECT_GE(fake.stats().nonzero_points - before, 1);
  EXPECT_LE(fake.stats().nonzero_points - before, 10);
  // stop() is immediate.
  a.command_twist(forward(0.1));
  a.stop();
  const long at_stop = fake.stats().nonzero_points;
  ASSERT_TRUE(eventually([&] { return fake.stats().points_since_last_nonzero >= 3; }));
  EXPECT_LE(fake.stats().nonzero_points - at_stop, 1);  // at most the tick in flight
  arm.managed->deactivate();
  arm.managed->cleanup();
  EXPECT_EQ(fake.stats().initialized, 0);
  EXPECT_EQ(fake.stats().control_started, 0);
  EXPECT_EQ(fake.stats().last_velocity[0], 0.0f);
}

// The pose the API reports (X, Y, Z, ThetaX, ThetaY, ThetaZ) with all three angles set:
// Kinova's Euler-XYZ convention, R = Rx(ThetaX) Ry(ThetaY) Rz(ThetaZ), as the vendor's
// ROS driver (kinova-ros, EulerXYZ2Quaternion) converts it, written out as its quaternion.
TEST(KinovaArm, ReadsThePoseAsKinovasEulerXyzWithEveryAngleSet) {
  const double tx = 0.4, ty = -0.5, tz = 0.6;
  ScopedEnv start("FAKE_KINOVA_START_POSE", "0.1 -0.2 0.3 0.4 -0.5 0.6");
  FakeKinova fake;
  PluginUnderTest arm("kinova_arm", PluginKind::arm);
  arm.configure(arm_config(false));
  arm.managed->activate();
  const Eigen::Isometry3d T = arm.as<Arm>().T_base_tool();
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(0.1, -0.2, 0.3), 1e-6))
      << T.translation().transpose();
  const double sx = std::sin(tx / 2), cx = std::cos(tx / 2), sy = std::sin(ty / 2),
               cy = std::cos(ty / 2), sz = std::sin(tz / 2), cz = std::cos(tz / 2);
  const Eigen::Quaterniond expected(cx * cy * cz - sx * sy * sz, sx * cy * cz + cx * sy * sz,
                                    cx * sy * cz - sx * cy * sz, sx * sy * cz + cx * cy * sz);
  const Eigen::Quaterniond got(T.linear());
  EXPECT_NEAR(std::abs(got.dot(expected)), 1.0, 1e-6)
      << "got " << got.coeffs().transpose() << ", expected " << expected.coeffs().transpose();
  // Another order (Z-Y-X) would be a different rotation for these angles.
  const Eigen::Quaterniond zyx(Eigen::AngleAxisd(tz, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(ty, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(tx, Eigen::Vector3d::UnitX()));
  EXPECT_LT(std::abs(zyx.dot(expected)), 0.99);
  arm.managed->deactivate();
  arm.managed->cleanup();
}

TEST(KinovaArm, RefusesMotionUntilArmed) {
  FakeKinova fake;
  PluginUnderTest arm("kinova_arm", PluginKind::arm);
  arm.configure(arm_config(false));
  arm.managed->activate();
  auto& a = arm.as<Arm>();
  for (int i = 0; i < 20; ++i) {
    a.command_twist(forward(0.1));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(eventually([&] { return fake.stats().zero_points >= 10; }));
  EXPECT_EQ(fake.stats().nonzero_points, 0);
}

TEST(KinovaArm, LimitsSpeed) {
  FakeKinova fake;
  PluginUnderTest arm("kinova_arm", PluginKind::arm);
  arm.configure(arm_config(true) + "max_linear_mps: 0.05\n");
  arm.managed->activate();
  auto& a = arm.as<Arm>();
  ASSERT_TRUE(eventually([&] {
    a.command_twist(forward(3.0));
    return fake.stats().nonzero_points > 0;
  }));
  EXPECT_NEAR(fake.stats().last_velocity[0], 0.05f, 1e-6);
}

std::string arm_error(const std::string& yaml) {
  PluginUnderTest arm("kinova_arm", PluginKind::arm);
  try {
    arm.configure(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(KinovaArm, MissingLibraryOrSymbolOrArmAreClearErrors) {
  FakeKinova fake;
  std::string e = arm_error(arm_config(true, "/nonexistent/Kinova.API.USBCommandLayerUbuntu.so"));
  EXPECT_NE(e.find("the Kinova USB API not found"), std::string::npos) << e;
  e = arm_error(arm_config(true, GGTWIN_FAKE_RS2));
  EXPECT_NE(e.find("lacks the function 'InitAPI'"), std::string::npos) << e;
  {
    ScopedEnv rc("FAKE_KINOVA_INIT_RC", "2001");
    e = arm_error(arm_config(true));
  }
  EXPECT_NE(e.find("InitAPI failed with error code 2001"), std::string::npos) << e;
  EXPECT_EQ(fake.stats().control_started, 0);
}

TEST(KinovaArm, ADeviceErrorStopsTheArmAndEndsTheRunWithTheCode) {
  FakeKinova fake;
  ScopedEnv fail("FAKE_KINOVA_SEND_FAIL_AFTER", "20");
  PluginUnderTest arm("kinova_arm", PluginKind::arm);
  arm.configure(arm_config(true));
  arm.managed->activate();
  const std::string reason = test::move_arm_until_it_stops(arm.as<Arm>(), 0.1, 10.0);
  EXPECT_NE(reason.find("SendBasicTrajectory failed with error code 1015"), std::string::npos)
      << reason;
  EXPECT_NE(reason.find("arm stopped"), std::string::npos);
  arm.managed.reset();
  EXPECT_EQ(fake.stats().initialized, 0);
}

TEST(KinovaArm, ANonFinitePoseStopsTheArmInTheSameCycleAndEndsTheRunWithTheReason) {
  FakeKinova fake;
  ScopedEnv fault("FAKE_KINOVA_POSE_FAULT", "nan:40");
  PluginUnderTest arm("kinova_arm", PluginKind::arm);
  arm.configure(arm_config(true));
  arm.managed->activate();
  const std::string reason = test::move_arm_until_it_stops(arm.as<Arm>(), 0.05, 10.0);
  EXPECT_NE(reason.find("pose that is not finite"), std::string::npos) << reason;
  EXPECT_NE(reason.find("arm stopped"), std::string::npos) << reason;
  const FakeKinovaStats s = fake.stats();
  ASSERT_EQ(s.pose_fault_active, 1);
  EXPECT_GT(s.nonzero_points, 0) << "the arm never moved before the fault";
  // The tick that read the bad pose sent zero: no moving point after the fault.
  EXPECT_EQ(s.moving_points_after_pose_fault, 0);
  EXPECT_GT(s.zero_points, 0);
}

TEST(KinovaArm, AFrozenPoseReadingStopsTheArmOnceItIsSeenAndEndsTheRun) {
  FakeKinova fake;
  ScopedEnv fault("FAKE_KINOVA_POSE_FAULT", "freeze:40");
  PluginUnderTest arm("kinova_arm", PluginKind::arm);
  arm.configure(arm_config(true));
  arm.managed->activate();
  const auto t0 = std::chrono::steady_clock::now();
  const std::string reason = test::move_arm_until_it_stops(arm.as<Arm>(), 0.05, 10.0);
  EXPECT_NE(reason.find("frozen reading"), std::string::npos) << reason;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  // Moving points are sent only until the 0.5 s of unchanged readings are up (about 50
  // at 100 Hz, more on a loaded machine), then none.
  const long moving = fake.stats().moving_points_after_pose_fault;
  EXPECT_GT(moving, 10);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(fake.stats().moving_points_after_pose_fault, moving) << "still moving after the stop";
}

TEST(KinovaGripper, SharesTheArmSessionAndDrivesTheFingers) {
  FakeKinova fake;
  SharedResources rig_store;  // what a Rig hands its plugins
  PluginUnderTest arm("kinova_arm", PluginKind::arm);
  PluginUnderTest gripper("kinova_gripper", PluginKind::gripper);
  arm.shared = &rig_store;
  gripper.shared = &rig_store;
  arm.configure(arm_config(true));
  gripper.configure("library: " + std::string(GGTWIN_FAKE_KINOVA) + "\nmax_width_m: 0.08\n");
  arm.managed->activate();
  gripper.managed->activate();
  auto& g = gripper.as<Gripper>();
  EXPECT_NEAR(g.state().width_m, 0.08, 1e-9);  // fingers at 0 units: open
  g.command_width(0.04, 10.0);                 // half closed: 3200 units
  EXPECT_TRUE(eventually([&] { return std::abs(g.state().width_m - 0.04) < 0.002; }));
  EXPECT_NEAR(fake.stats().fingers, 3200.0f, 200.0f);
  g.command_velocity(0.05);  // opening
  EXPECT_TRUE(eventually([&] {
    g.command_velocity(0.05);
    return g.state().width_m > 0.06;
  }));
  gripper.managed.reset();
  EXPECT_EQ(fake.stats().initialized, 1);  // the arm still holds the session
  arm.managed.reset();
  EXPECT_EQ(fake.stats().initialized, 0);
}

}  // namespace
}  // namespace ggtwin
