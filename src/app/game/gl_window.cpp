#include "app/game/gl_window.h"

namespace redline {

std::unique_ptr<GlWindow> GlWindow::open(const GlWindowSettings& s, std::string& error) {
  // Without X11 or Wayland there is nothing to show a window on; asking SDL anyway makes
  // libwayland print its own complaint. A console (KMS) game needs SDL_VIDEODRIVER=kmsdrm.
  if (!s.hidden && SDL_getenv("SDL_VIDEODRIVER") == nullptr && SDL_getenv("DISPLAY") == nullptr &&
      SDL_getenv("WAYLAND_DISPLAY") == nullptr) {
    error = "no display: neither DISPLAY nor WAYLAND_DISPLAY is set";
    return nullptr;
  }
  if (SDL_WasInit(SDL_INIT_VIDEO) == 0 && SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
    error = std::string("no display: ") + SDL_GetError();
    return nullptr;
  }
  // With no display SDL falls back to its offscreen driver by itself. That is no display for a
  // game window; only when asked for by name (SDL_VIDEODRIVER=offscreen) is it what is wanted.
  const char* driver = SDL_GetCurrentVideoDriver();
  const char* asked = SDL_getenv("SDL_VIDEODRIVER");
  const bool headless_driver = driver != nullptr && (SDL_strcmp(driver, "offscreen") == 0 || SDL_strcmp(driver, "dummy") == 0);
  if (!s.hidden && headless_driver && (asked == nullptr || SDL_strcmp(asked, driver) != 0)) {
    error = std::string("no display: SDL found only its '") + driver + "' video driver";
    return nullptr;
  }
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
  Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI;
  if (s.hidden) flags |= SDL_WINDOW_HIDDEN;
  if (s.fullscreen) flags |= SDL_WINDOW_FULLSCREEN_DESKTOP;
  std::unique_ptr<GlWindow> w(new GlWindow);
  w->window_ = SDL_CreateWindow("Redline", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, s.width, s.height, flags);
  if (w->window_ == nullptr) {
    error = std::string("no window: ") + SDL_GetError();
    return nullptr;
  }
  w->context_ = SDL_GL_CreateContext(w->window_);
  if (w->context_ == nullptr) {
    error = std::string("no OpenGL 3.3 core context: ") + SDL_GetError();
    return nullptr;
  }
  SDL_GL_SetSwapInterval(s.vsync ? 1 : 0);
  return w;
}

GlWindow::~GlWindow() {
  if (context_ != nullptr) SDL_GL_DeleteContext(context_);
  if (window_ != nullptr) SDL_DestroyWindow(window_);
  SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

void GlWindow::size(int& width, int& height) const { SDL_GL_GetDrawableSize(window_, &width, &height); }

void GlWindow::toggleFullscreen() {
  const bool full = (SDL_GetWindowFlags(window_) & SDL_WINDOW_FULLSCREEN_DESKTOP) != 0;
  SDL_SetWindowFullscreen(window_, full ? 0 : SDL_WINDOW_FULLSCREEN_DESKTOP);
}

}  // namespace redline
