# ggtwin::sim_base: Bullet, whose types appear in the twin's public headers (included as
# SYSTEM), and the Eigen <-> Bullet conversions every other sim library uses.
find_package(Bullet REQUIRED)
ggtwin_sim_library(base)
target_include_directories(ggtwin_sim_base SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS})
target_link_libraries(ggtwin_sim_base PUBLIC Eigen3::Eigen ${BULLET_LIBRARIES})
