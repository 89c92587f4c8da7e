# render: assets + OpenGL 3.3 core (libepoxy). Draws a read-only snapshot of the sim.

# The shaders of data/shaders embedded in the library (render/gl/shader_library.h says why).
file(GLOB REDLINE_SHADER_FILES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/data/shaders/*.glsl"
  "${CMAKE_SOURCE_DIR}/data/shaders/*.vert" "${CMAKE_SOURCE_DIR}/data/shaders/*.frag")
set(REDLINE_SHADER_INC "${CMAKE_CURRENT_BINARY_DIR}/generated/shader_sources.inc")
add_custom_command(OUTPUT "${REDLINE_SHADER_INC}"
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_SOURCE_DIR}/data/shaders -DOUT=${REDLINE_SHADER_INC}
    -P ${CMAKE_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${REDLINE_SHADER_FILES} ${CMAKE_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding data/shaders")

add_library(redline_render STATIC mat4.cpp frustum.cpp clipped_projection.cpp occlusion_culler.cpp skyline.cpp chunked_mesh.cpp camera.cpp
  interpolate.cpp renderer.cpp renderer_car.cpp ghost_car.cpp car_lights.cpp quality_preset.cpp render_scale.cpp time_of_day.cpp smooth_normals.cpp surface_detail.cpp
  gl/shader_library.cpp gl/program.cpp gl/debug_output.cpp gl/gpu_timer.cpp gl/scene_vertex_attributes.cpp gl/colour_target.cpp
  passes/sky_pass.cpp passes/hdr_targets.cpp passes/shadow_map.cpp passes/effects_emit.cpp passes/effects_sparks.cpp passes/effects_pass.cpp passes/effects_pass_sparks.cpp passes/scenery_pass.cpp passes/upscale_pass.cpp
  software/allowed_cpus.cpp software/smoothing_filter.cpp software/cpu_smoothing_pass.cpp software/bilinear_upscale.cpp
  "${REDLINE_SHADER_INC}")
target_include_directories(redline_render PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
find_package(Threads REQUIRED)
target_link_libraries(redline_render PUBLIC redline_assets PkgConfig::EPOXY Threads::Threads PRIVATE meshoptimizer::meshoptimizer)
redline_layer_headers(redline_render render)
redline_warnings(redline_render)
