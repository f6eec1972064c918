// A bare btMultiBodyDynamicsWorld for robot tests (no table, no objects), so the robot
// suites do not depend on the world plugin.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <filesystem>
#include <memory>

namespace ggtwin::test {

struct BareBulletWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  double step_s = 1.0 / 240.0;

  explicit BareBulletWorld(double gravity_mps2 = 9.81) {
    world.setGravity(btVector3(0, 0, static_cast<btScalar>(-gravity_mps2)));
    world.getSolverInfo().m_numIterations = 50;
  }
  void step() {
    world.stepSimulation(static_cast<btScalar>(step_s), 0, static_cast<btScalar>(step_s));
  }
};

inline std::filesystem::path robot_urdf() {
  return std::filesystem::path(GGTWIN_SOURCE_DIR) / "robots" / "mico_kg2.urdf";
}

}  // namespace ggtwin::test
