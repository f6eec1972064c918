# ggtwin::sim_physics: the PhysicsWorld interface (the "world" role in the twin), its
# Bullet implementation BulletWorld and the contact scans of the sim plugins.
ggtwin_sim_library(physics SOURCES src/physics_world.cc src/bullet_world.cc src/contact_scan.cc)
target_link_libraries(ggtwin_sim_physics PUBLIC ggtwin::core ggtwin::sim_base ggtwin::sim_assets
                                                ggtwin::sim_robot)
