#include "app/gl_window.h"

namespace redline {

std::unique_ptr<GlWindow> GlWindow::open(const GlWindowSettings& s, std::string& error) {
  if (SDL_WasInit(SDL_INIT_VIDEO) == 0 && SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
    error = std::string("no display: ") + SDL_GetError();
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
