# ggtwin::sim_render: depth images of the world's meshes (render_mesh, render_depth) by
# OpenGL (render_egl.cc) or ray casts (render_raycast.cc).
ggtwin_sim_library(render)
target_link_libraries(ggtwin_sim_render PUBLIC ggtwin::core ggtwin::sim_base
                                        PRIVATE ggtwin::sim_physics Threads::Threads)
# Depth rendering (render_egl.cc): OpenGL through EGL with no display (GLVND's
# libOpenGL + libEGL; Mesa's llvmpipe where there is no GPU). Headers as SYSTEM.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
target_link_libraries(ggtwin_sim_render PRIVATE OpenGL::OpenGL OpenGL::EGL)
