#pragma once
// Dear ImGui bound to an SDL window and its OpenGL 3.3 context: the platform backend
// (imgui_impl_sdl) and the renderer backend (imgui_impl_opengl3) kept apart, as ImGui does.
// One per window; the HUD and the tuning panel draw between beginFrame and endFrame.

#include <SDL.h>

namespace redline {

class ImGuiLayer {
 public:
  ImGuiLayer(SDL_Window* window, SDL_GLContext context);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  /// Feeds one SDL event to ImGui; true when ImGui wants it (the mouse is over a panel).
  bool handle(const SDL_Event& event);
  void beginFrame();
  /// Draws what was built since beginFrame into the current framebuffer.
  void endFrame();
  /// The mouse is over an ImGui window (the game pauses while the player tunes).
  [[nodiscard]] bool mouseOverPanel() const;
};

}  // namespace redline
