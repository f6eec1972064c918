// Dropped objects come to rest in physically plausible poses: a cube lies on a face
// (it used to stay balanced on a corner, held by a huge rolling friction against the
// table), and the table pair's rolling friction is the object's own.
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ggtwin/sim/box_drop.h"
#include "ggtwin/sim/bullet_world.h"
#include "ggtwin/sim/object_manifest.h"

namespace ggtwin::sim {
namespace {

ObjectSpec household_object(const std::string& name) {
  const auto dir = std::filesystem::path(GGTWIN_SOURCE_DIR) / "objects";
  return load_object_manifest(dir / "household.yaml").get(name);
}

// Cosine of the angle between the table normal and the object axis closest to it.
double up_alignment(const Eigen::Isometry3d& T) { return T.linear().row(2).cwiseAbs().maxCoeff(); }

TEST(DroppedObjectsRest, ADroppedCubeLiesOnAFaceAndStaysStill) {
  const ObjectSpec die = household_object("die");  // 25 mm cube
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    BulletWorld world;
    drop_objects(world, {die}, seed);
    const SimObject o = world.objects().front();
    const Eigen::Isometry3d before = o.T_base_object;
    const double height_m = before.translation().z() - world.table_top_z_m();
    EXPECT_NEAR(height_m, 0.0125, 0.0015) << "seed " << seed;  // on a face, not a corner
    EXPECT_GT(up_alignment(before), std::cos(3.0 * M_PI / 180.0)) << "seed " << seed;
    // Woken (as an approaching finger does), it must not tip, drift or spin.
    const_cast<btCollisionObject*>(o.body)->activate(true);
    for (int i = 0; i < static_cast<int>(std::lround(2.0 / world.step_s())); ++i) world.step();
    const Eigen::Isometry3d after = world.objects().front().T_base_object;
    EXPECT_LT((after.translation() - before.translation()).norm(), 0.001) << "seed " << seed;
    EXPECT_LT(Eigen::AngleAxisd(after.linear() * before.linear().transpose()).angle(),
              1.0 * M_PI / 180.0)
        << "seed " << seed;
  }
}

TEST(DroppedObjectsRest, RollingFrictionAgainstTheTableIsTheObjectsOwn) {
  ObjectSpec ball = household_object("ball");
  BulletWorld world;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, 0.033);
  const int id = world.add_object(ball, T);
  for (int i = 0; i < 10; ++i) world.step();
  const btCollisionObject* body = world.objects().front().body;
  ASSERT_EQ(world.object_id_of(body), id);
  btDispatcher& d = *world.dynamics().getDispatcher();
  int points = 0;
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    if (pm->getBody0() != body && pm->getBody1() != body) continue;
    for (int k = 0; k < pm->getNumContacts(); ++k, ++points)
      EXPECT_NEAR(pm->getContactPoint(k).m_combinedRollingFriction, ball.rolling_friction, 1e-6);
  }
  EXPECT_GT(points, 0);
}

}  // namespace
}  // namespace ggtwin::sim
