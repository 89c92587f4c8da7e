#pragma once
// An SDL2 window with an OpenGL 3.3 core context, or the reason there is none (no display, no
// EGL under SDL_VIDEODRIVER=offscreen): the game window for `play`, a hidden one for `render`
// and the GL tests.

#include <SDL.h>

#include <memory>
#include <string>

namespace redline {

struct GlWindowSettings {
  int width = 1280, height = 720;
  bool hidden = false;      ///< Offscreen rendering: never shown.
  bool fullscreen = false;  ///< Desktop-size borderless fullscreen.
  bool vsync = true;
};

class GlWindow {
 public:
  /// Null with `error` set when no window or context can be made.
  static std::unique_ptr<GlWindow> open(const GlWindowSettings& settings, std::string& error);
  ~GlWindow();
  GlWindow(const GlWindow&) = delete;
  GlWindow& operator=(const GlWindow&) = delete;

  [[nodiscard]] SDL_Window* window() const { return window_; }
  [[nodiscard]] SDL_GLContext context() const { return context_; }
  /// The drawable size in pixels.
  void size(int& width, int& height) const;
  void toggleFullscreen();

 private:
  GlWindow() = default;
  SDL_Window* window_ = nullptr;
  SDL_GLContext context_ = nullptr;
};

}  // namespace redline
