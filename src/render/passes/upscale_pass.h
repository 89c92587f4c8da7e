#pragma once
// The upscale pass (render/render_scale.h). Input: the scene target, drawn at the render scale's
// size with every pass of the frame (shadow, opaque, transparent, effects, the edge blend).
// Output: the window's viewport, each of its pixels from a bilinear tap at its place in the target,
// sharpened in the same pass by contrast-adaptive sharpening (data/shaders/upscale.frag), or,
// with sharpness 0, by glBlitFramebuffer's bilinear filter alone. The HUD is drawn after, into
// the window at its own pixels.

#include <epoxy/gl.h>

#include <memory>

#include "render/gl/program.h"
#include "render/render_settings.h"

namespace redline {

class UpscalePass {
 public:
  UpscalePass() = default;  ///< The program is made on the first sharpened frame (a current context then).

  /// Draws the `scene_w`×`scene_h` target (`scene_fbo`, `scene_texture`, filtered linearly) over
  /// the rectangle `to` of the bound draw framebuffer `window` (GL's rows: `to.y` is the rectangle's
  /// bottom row counted from the bottom); `sharpness` from 0 (bilinear only) to 1. Returns the
  /// draw calls made (the blit counts as one). Leaves depth testing off and `window` bound.
  int run(GLuint scene_fbo, GLuint scene_texture, int scene_w, int scene_h, GLuint window, ViewportPx to, float sharpness,
          GLuint empty_vao);

 private:
  std::unique_ptr<Program> program_;
};

}  // namespace redline
