# ggtwin::sim_physics: the PhysicsWorld interface (the "world" role in the twin), its
# Bullet implementation BulletWorld, the contact scans of the sim plugins, and the box
# drop and lift test, procedures on any PhysicsWorld.
ggtwin_sim_library(physics)
target_link_libraries(ggtwin_sim_physics PUBLIC ggtwin::core ggtwin::sim_base ggtwin::sim_assets
                                                ggtwin::sim_robot)
