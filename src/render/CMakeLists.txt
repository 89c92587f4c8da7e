# render: assets + OpenGL 3.3 core (libepoxy). Draws a read-only snapshot of the sim.
add_library(redline_render STATIC mat4.cpp frustum.cpp clipped_projection.cpp occlusion_culler.cpp skyline.cpp chunked_mesh.cpp gl_program.cpp camera.cpp
  interpolate.cpp renderer.cpp ghost_car.cpp allowed_cpus.cpp smoothing_filter.cpp)
find_package(Threads REQUIRED)
target_link_libraries(redline_render PUBLIC redline_assets PkgConfig::EPOXY Threads::Threads PRIVATE meshoptimizer::meshoptimizer)
redline_layer_headers(redline_render render)
redline_warnings(redline_render)
