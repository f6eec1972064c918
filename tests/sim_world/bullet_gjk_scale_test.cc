// Pins the Bullet limitation the gripper works around (plugins/sim_gripper,
// `pad_contact_breaking_m`): Debian's float Bullet 3.24 misjudges the distance between
// millimetre shapes once they are turned off the world's axes, since its GJK stops on
// absolute tolerances made for bodies of 5 cm and more. A sphere sunk 0.8 mm into a
// KG-2 pad (a 12 x 22 x 50 mm box) reads as 2.9 mm apart when the pad is turned 0.05 rad
// about the vertical; the same pair ten times larger reads right. If this test fails,
// Bullet has been fixed and the workaround can be measured again without it.
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <gtest/gtest.h>

namespace {

// Bullet's signed distance between the pad and a sphere sunk 0.8 mm into its +x face,
// everything scaled by `scale`, the pair turned `yaw_rad` about z; in unscaled metres.
double pad_sphere_distance_m(double scale, double yaw_rad) {
  const auto s = static_cast<btScalar>(scale);
  btBoxShape pad(btVector3(0.006f, 0.011f, 0.025f) * s);
  btSphereShape sphere(0.009f * s);
  const btTransform T_pad(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(yaw_rad)),
                          btVector3(0.45f, 0.0f, 0.1f) * s);
  const btTransform T_sphere =
      T_pad * btTransform(btQuaternion::getIdentity(), btVector3(0.0142f, 0.0003f, 0.004f) * s);
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&pad, &sphere, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput in;
  in.m_transformA = T_pad;
  in.m_transformB = T_sphere;
  in.m_maximumDistanceSquared = 0.01f * s * s;
  btPointCollector out;
  gjk.getClosestPoints(in, out, nullptr);
  EXPECT_TRUE(out.m_hasResult);
  return static_cast<double>(out.m_distance) / scale;
}

TEST(BulletGjkAtMillimetreScale, ReadsASunkSphereRightOnTheAxes) {
  EXPECT_NEAR(pad_sphere_distance_m(1.0, 0.0), -0.0008, 1e-5);
}

TEST(BulletGjkAtMillimetreScale, ReadsASunkSphereAsApartOffTheAxes) {
  EXPECT_GT(pad_sphere_distance_m(1.0, 0.05), 0.002);
}

TEST(BulletGjkAtMillimetreScale, ReadsTheSamePairTenTimesLargerRight) {
  EXPECT_NEAR(pad_sphere_distance_m(10.0, 0.05), -0.0008, 1e-5);
}

}  // namespace
