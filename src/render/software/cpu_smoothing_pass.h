#pragma once
// The low preset's smoothing pass on the CPU, for a software rasteriser only (renderer.cpp makes
// one where GL_RENDERER names one). Input: the scene as drawn into the window's framebuffer, and
// the skyline's bands (render/skyline.h). Output: the same framebuffer, with the blocks the
// smoothing changed copied back. On llvmpipe the shader's five taps are gathers through the
// sampler's generic code; here the same sums run over the image read back (smoothing_filter.h).

#include <epoxy/gl.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "render/gl/colour_target.h"
#include "render/gl/program.h"
#include "render/render_settings.h"
#include "render/skyline.h"
#include "render/software/smoothing_filter.h"

namespace redline {

class CpuSmoothingPass {
 public:
  CpuSmoothingPass();  ///< Needs a current context; one filter thread per CPU this process may use.
  ~CpuSmoothingPass();
  CpuSmoothingPass(const CpuSmoothingPass&) = delete;
  CpuSmoothingPass& operator=(const CpuSmoothingPass&) = delete;

  /// Smooths the bound window framebuffer (`width`×`height`) below `skyline`; `sky` (RGBA8 as
  /// a little-endian word, R low) is what the open sky above holds. Returns the draw calls made.
  /// `framebuffer`: the one bound, read back (0, the window's; a split-screen viewport's own).
  /// `copy_back` false: the smoothed frame stays in memory for upscale() and the framebuffer is
  /// left as drawn.
  int run(const Skyline& skyline, int width, int height, std::uint32_t sky, GLuint framebuffer = 0,
          bool copy_back = true);

  /// After run(..., copy_back = false): its frame, the sky above its skyline, scaled up by
  /// bilinear_upscale.h on this thread and one more, uploaded and copied into the rectangle `to`
  /// of `window` (GL's rows: `to.y` counted from the bottom). Returns the draw calls made (the
  /// copy, a same-size blit, counts one). The render scale below 1 on a software rasteriser.
  /// `sharpness` 0: bilinear alone; up to 1, the frame sharpened first (bilinear_upscale.h's
  /// sharpenRows, at the frame's own size, a fraction of the window's pixels).
  int upscale(GLuint window, ViewportPx to, float sharpness);

 private:
  std::unique_ptr<SmoothingFilter> filter_;
  Program copy_;
  GLuint copy_vao_ = 0, copy_vbo_ = 0, smoothed_tex_ = 0;
  int smoothed_w_ = 0, smoothed_h_ = 0;
  std::vector<std::uint32_t> read_back_, smoothed_;  ///< RGBA8, row 0 at the bottom.
  std::vector<std::uint8_t> changed_, row_changed_;   ///< SmoothingFilter::run's flags; a block row's.
  std::vector<SmoothingBand> bands_;
  std::vector<float> copy_rects_;  ///< Two triangles a rectangle, device x and y.
  int run_w_ = 0, run_h_ = 0, run_top_ = 0;  ///< The last run's frame and the rows it smoothed.
  std::uint32_t run_sky_ = 0;
  std::vector<std::uint32_t> upscaled_;            ///< upscale()'s output, the rectangle's size.
  std::vector<std::uint32_t> sharpened_;           ///< The last run's frame sharpened (run's size).
  std::vector<std::uint32_t> scratch_a_, scratch_b_;  ///< A blended input row per thread.
  ColourTarget upscaled_target_;                   ///< upscaled_ uploaded, blitted to the window.
  int upscaled_w_ = 0, upscaled_h_ = 0;
};

}  // namespace redline
