# ui: render + Dear ImGui: the HUD and the tuning panel.
# ImGui's SDL2 and OpenGL3 backends, compiled from Debian's sources without our warnings (they are
# third-party code); the OpenGL3 backend loads its own GL entry points.
add_library(redline_imgui_backends STATIC ${IMGUI_BACKENDS_DIR}/imgui_impl_sdl.cpp
  ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
target_include_directories(redline_imgui_backends SYSTEM PUBLIC /usr/include/imgui/backends)
target_link_libraries(redline_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::SDL2 ${CMAKE_DL_LIBS})
set_target_properties(redline_imgui_backends PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(redline_ui STATIC hud.cpp imgui_layer.cpp tuning_panel.cpp)
target_link_libraries(redline_ui PUBLIC redline_render redline_imgui_backends)
redline_warnings(redline_ui)
