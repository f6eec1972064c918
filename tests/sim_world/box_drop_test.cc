// Box-drop placement, determinism and perturbation of the Bullet world.
#include "ggtwin/sim/box_drop.h"

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "ggtwin/error.h"
#include "ggtwin/sim/bullet_world.h"
#include "ggtwin/sim/object_manifest.h"

namespace ggtwin::sim {
namespace {

std::filesystem::path objects_dir() { return std::filesystem::path(GGTWIN_SOURCE_DIR) / "objects"; }

std::vector<ObjectSpec> household() {
  return load_object_manifest(objects_dir() / "household.yaml").objects;
}

TEST(BoxDrop, HouseholdObjectsSettleInsideTheWorkspace) {
  BulletWorld world;
  const auto ids = drop_objects(world, household(), 7);
  ASSERT_EQ(ids.size(), 12u);
  for (const SimObject& o : world.objects()) {
    const Eigen::Vector3d p = o.T_base_object.translation();
    EXPECT_TRUE(world.workspace().contains(p.head<2>(), 0.01)) << o.name << " at " << p.transpose();
    EXPECT_GT(p.z(), world.table_top_z_m() - 0.01) << o.name;
    EXPECT_LT(p.z(), world.table_top_z_m() + 0.25) << o.name;
  }
  // Twelve in a heap may still shift when the drop hands over (its settling is bounded
  // by settle_max_s), so they get more time to come to rest here; how many heaps were
  // still moving, and for how long, is in docs/design.md.
  EXPECT_TRUE(world.settle(4.0));
}

std::uint64_t hash_after(std::uint64_t seed, int steps) {
  BulletWorld world;
  drop_objects(world, household(), seed);
  for (int i = 0; i < steps; ++i) world.step();
  return world.state_hash();
}

TEST(Determinism, SameSeedGivesTheSameStateHashAfter2000Steps) {
  EXPECT_EQ(hash_after(3, 2000), hash_after(3, 2000));
}

TEST(Determinism, DifferentSeedGivesADifferentState) {
  EXPECT_NE(hash_after(3, 10), hash_after(4, 10));
}

// A ball touches the table at a point, where Bullet has no torsional friction unless
// asked: spun about the vertical it would turn on the spot forever (a box drop left the
// golf ball doing so, and the world never came to rest).
TEST(Friction, ABallSpunOnTheTableComesToRest) {
  BulletWorld world;
  const ObjectSpec ball = load_object_manifest(objects_dir() / "household.yaml").get("golf_ball");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.45, 0.0, world.table_top_z_m() + 0.0214);
  world.add_object(ball, T);
  ASSERT_TRUE(world.settle(1.0));
  // The body is the world's own; spinning it is what a collision in a drop does.
  auto* body = const_cast<btRigidBody*>(btRigidBody::upcast(world.objects().front().body));
  body->activate(true);
  body->setAngularVelocity(btVector3(0, 0, 5));
  EXPECT_TRUE(world.settle(3.0)) << "still spinning at " << body->getAngularVelocity().length()
                                 << " rad/s";
  EXPECT_NEAR((world.objects().front().T_base_object.translation() - T.translation()).norm(), 0.0,
              0.005);
}

ObjectSpec one_object(const std::string& entry_yaml) {
  return parse_object_manifest("set: t\nobjects:\n  - name: o\n" + entry_yaml, "t.yaml", ".")
      .objects.front();
}

// A ball rolling at 10 mm/s without rolling resistance never comes to rest. Bullet's
// default sleeping (after 2 s under 0.8 m/s) froze it there and settle() reported a world
// at rest; the first touch woke it, still rolling. So a box drop had left a vase rolling
// and a clamp rocking on its end, and they went on in the middle of static attempts.
TEST(Settling, ABodyStillRollingIsNotPutToSleep) {
  BulletWorld world;
  const ObjectSpec ball = one_object(
      "    mass_kg: 0.05\n    rolling_friction_m: 0\n    parts:\n"
      "      - sphere: {radius_m: 0.02}\n");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.40, 0.0, world.table_top_z_m() + 0.02);
  world.add_object(ball, T);
  auto* body = const_cast<btRigidBody*>(btRigidBody::upcast(world.objects().front().body));
  body->activate(true);
  body->setLinearVelocity(btVector3(0.01f, 0, 0));
  body->setAngularVelocity(btVector3(0, 0.01f / 0.02f, 0));
  EXPECT_FALSE(world.settle(3.0));
  EXPECT_NE(body->getActivationState(), ISLAND_SLEEPING);
  EXPECT_GT(body->getLinearVelocity().length(), 0.008f);
}

TEST(Perturbation, MovesAnObjectByTheAskedTranslationAndRotation) {
  BulletWorld world;
  const ObjectSpec die = load_object_manifest(objects_dir() / "household.yaml").get("die");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.40, 0.0, 0.0125);
  const int id = world.add_object(die, T);
  world.settle(1.0);
  const Eigen::Isometry3d before = world.objects().front().T_base_object;
  const Eigen::AngleAxisd rot(25.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ());
  world.perturb_object(id, Eigen::Vector3d(0.1, 0.02, 0.0), rot);
  const Eigen::Isometry3d after = world.objects().front().T_base_object;
  EXPECT_NEAR((after.translation() - before.translation() - Eigen::Vector3d(0.1, 0.02, 0)).norm(),
              0.0, 1e-5);
  const Eigen::AngleAxisd turned(after.linear() * before.linear().transpose());
  EXPECT_NEAR(turned.angle(), rot.angle(), 1e-4);
  world.settle(1.0);  // stays where it was put (resting on the table)
  const Eigen::Isometry3d settled = world.objects().front().T_base_object;
  EXPECT_NEAR((settled.translation() - after.translation()).norm(), 0.0, 2e-3);
  EXPECT_THROW(world.perturb_object(999, Eigen::Vector3d::Zero(), rot), InputError);
}

TEST(Objects, AddAndRemoveKeepIdsAndNames) {
  BulletWorld world;
  const auto specs = household();
  const int a = world.add_object(specs[0], Eigen::Isometry3d::Identity());
  const int b = world.add_object(specs[1], Eigen::Isometry3d::Identity());
  EXPECT_NE(a, b);
  EXPECT_EQ(world.objects().size(), 2u);
  EXPECT_EQ(world.object_id_of(world.objects()[1].body), b);
  world.remove_object(a);
  ASSERT_EQ(world.objects().size(), 1u);
  EXPECT_EQ(world.objects()[0].name, specs[1].name);
  EXPECT_EQ(world.object_id_of(world.table_body()), -1);
}

TEST(Objects, EveryProjectSetLoadsAndBuilds) {
  for (const auto& [set, count] : std::vector<std::pair<std::string, std::size_t>>{
           {"adversarial", 8}, {"household", 12}, {"viereck", 10}}) {
    const ObjectManifest m = load_object_manifest(objects_dir() / (set + ".yaml"));
    EXPECT_EQ(m.set, set);
    EXPECT_EQ(m.objects.size(), count) << set;
    BulletWorld world;
    for (const auto& o : m.objects)
      EXPECT_NO_THROW(world.add_object(o, Eigen::Isometry3d::Identity())) << o.name;
  }
  const ObjectManifest h = load_object_manifest(objects_dir() / "household.yaml");
  for (const char* name : {"mug", "screwdriver", "marker", "die", "golf_ball", "clamp",
                           "teddy_bear", "cable", "duct_tape", "toothbrush", "rubber_duck", "ball"})
    EXPECT_NO_THROW((void)h.get(name)) << name;
}

}  // namespace
}  // namespace ggtwin::sim
