# The twin: one shared library per domain, each in its own folder with its own headers
# (<domain>/include/ggtwin/sim/...). They form a DAG, lowest first:
#   base        Bullet (headers and libraries) and Eigen <-> Bullet conversions
#   assets      meshes (OBJ/STL, HACD), object specs, manifests and Bullet shapes
#   robot       URDF model, Bullet multibody, arm velocity control, finger shapes
#   physics     PhysicsWorld, the Bullet world, contact scans
#   collision   FCL checks of gripper poses against objects and table
#   render      depth rendering of the world (EGL/OpenGL, ray casts)
#   sensors     the SR300 depth camera model
#   datagen     dataset generation (`ggtwin datagen`)
#   experiments grasp-experiment protocols and their summaries
# ggtwin::sim links them all, for plugins, apps and tests that use the twin as a whole.

# ggtwin_sim_library(DOMAIN): the shared library ggtwin_sim_<DOMAIN> (ggtwin::sim_<DOMAIN>)
# of the folder's src/*.cc, with the public headers in its include/.
function(ggtwin_sim_library domain)
  set(target ggtwin_sim_${domain})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc")
  add_library(${target} SHARED ${sources})
  add_library(ggtwin::sim_${domain} ALIAS ${target})
  set_target_properties(${target} PROPERTIES VERSION ${PROJECT_VERSION}
                                             SOVERSION ${PROJECT_VERSION_MAJOR}
                                             EXPORT_NAME sim_${domain})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  ggtwin_target_warnings(${target})
  install(TARGETS ${target} EXPORT ggtwinTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ggtwin DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

set(GGTWIN_SIM_DOMAINS base assets robot physics collision render sensors datagen experiments)
foreach(domain IN LISTS GGTWIN_SIM_DOMAINS)
  add_subdirectory(${domain})
endforeach()

add_library(ggtwin_sim INTERFACE)
add_library(ggtwin::sim ALIAS ggtwin_sim)
set_target_properties(ggtwin_sim PROPERTIES EXPORT_NAME sim)
foreach(domain IN LISTS GGTWIN_SIM_DOMAINS)
  target_link_libraries(ggtwin_sim INTERFACE ggtwin::sim_${domain})
endforeach()
install(TARGETS ggtwin_sim EXPORT ggtwinTargets)
