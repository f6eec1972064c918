// World "sim_world": the Bullet digital twin (ggtwin::sim::BulletWorld): table,
// gravity, fixed step, the object sets dropped into the workspace, perturbations and
// the lift test. Sim camera/arm/gripper plugins reach it with
// dynamic_cast<ggtwin::sim::PhysicsWorld*>(context.world). Choices: NOTES.md.
#include "ggtwin/sim/bullet_world.h"

GGTWIN_REGISTER_PLUGIN(ggtwin::sim::BulletWorld, "sim_world", "world",
                       "Bullet multibody world: table, object sets, box-drop placement, lift test")
