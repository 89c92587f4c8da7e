#include "render/software/cpu_smoothing_pass.h"

#include <algorithm>
#include <thread>

#include "render/software/allowed_cpus.h"
#include "render/software/bilinear_upscale.h"

namespace redline {

CpuSmoothingPass::CpuSmoothingPass() : copy_(programRecipe(ProgramId::Copy)) {
  // One thread for each CPU this process may use.
  const std::size_t allowed = allowedCpus().size();
  const std::size_t cpus = allowed > 0 ? allowed : std::thread::hardware_concurrency();
  filter_ = std::make_unique<SmoothingFilter>(static_cast<int>(std::clamp<std::size_t>(cpus, 1, 8)));
  glGenVertexArrays(1, &copy_vao_);
  glBindVertexArray(copy_vao_);
  glGenBuffers(1, &copy_vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, copy_vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindVertexArray(0);
}

CpuSmoothingPass::~CpuSmoothingPass() {
  glDeleteVertexArrays(1, &copy_vao_);
  glDeleteBuffers(1, &copy_vbo_);
  glDeleteTextures(1, &smoothed_tex_);
}

int CpuSmoothingPass::run(const Skyline& skyline, int width, int height, std::uint32_t sky, GLuint framebuffer,
                          bool copy_back) {
  const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const int spans = SmoothingFilter::changedSpans(width);
  read_back_.resize(pixels);
  smoothed_.resize(pixels);
  changed_.resize(static_cast<std::size_t>(spans) * static_cast<std::size_t>(height));
  bands_.clear();
  for (int b = 0; b < skyline.bands(); ++b) bands_.push_back({skyline.bandX0(b), skyline.bandX1(b), skyline.top(b)});
  const int top = SmoothingFilter::rowsWritten(bands_, width, height);
  run_w_ = width, run_h_ = height, run_top_ = top, run_sky_ = sky;
  if (top == 0) return 0;
  // The rows the filter reads (those below the highest skyline, and one more for its taps), read
  // back in pieces while the filter's other threads smooth those already in: the read-back
  // converts the window's BGRX to RGBA pixel by pixel, on this thread alone (0.95 ms a frame at
  // 1280×720, more than the filter on two threads).
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  constexpr int kPieceRows = 96;
  filter_->run(ImageView{read_back_.data(), width, height}, smoothed_, bands_, sky, changed_, [&](int from) {
    const int to = std::min({from + kPieceRows, top + 1, height});
    glReadPixels(0, from, width, to - from, GL_RGBA, GL_UNSIGNED_BYTE,
                 read_back_.data() + static_cast<std::size_t>(from) * static_cast<std::size_t>(width));
    return to;
  });

  if (!copy_back) return 0;
  // What changed, in blocks of kBlockRows rows by a flag's span, each row of blocks in runs: on a
  // software rasteriser the copy costs by the pixel, and at the default view about 5 % of the
  // pixels change, in 28 % of such blocks (against 70 % of the screen below the skyline).
  constexpr int kBlockRows = 16;
  copy_rects_.clear();
  const auto toX = [&](int x) { return 2.0f * static_cast<float>(x) / static_cast<float>(width) - 1.0f; };
  const auto toY = [&](int y) { return 2.0f * static_cast<float>(y) / static_cast<float>(height) - 1.0f; };
  for (int y0 = 0; y0 < top; y0 += kBlockRows) {
    const int y1 = std::min(y0 + kBlockRows, top);
    row_changed_.assign(static_cast<std::size_t>(spans), 0);
    for (int y = y0; y < y1; ++y) {
      const std::uint8_t* flags = changed_.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(spans);
      for (int k = 0; k < spans; ++k) row_changed_[static_cast<std::size_t>(k)] |= flags[k];
    }
    for (int k = 0; k < spans;) {
      if (row_changed_[static_cast<std::size_t>(k)] == 0) {
        ++k;
        continue;
      }
      int end = k;
      while (end < spans && row_changed_[static_cast<std::size_t>(end)] != 0) ++end;
      const float x0 = toX(k * SmoothingFilter::kChangedSpanPx);
      const float x1 = toX(std::min(end * SmoothingFilter::kChangedSpanPx, width));
      const float ya = toY(y0), yb = toY(y1);
      copy_rects_.insert(copy_rects_.end(), {x0, ya, x1, ya, x1, yb, x0, ya, x1, yb, x0, yb});
      k = end;
    }
  }
  if (copy_rects_.empty()) return 0;
  if (smoothed_tex_ == 0) glGenTextures(1, &smoothed_tex_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, smoothed_tex_);
  if (smoothed_w_ != width || smoothed_h_ != height) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    smoothed_w_ = width, smoothed_h_ = height;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, top, GL_RGBA, GL_UNSIGNED_BYTE, smoothed_.data());
  copy_.use();
  glUniform1i(copy_.uniform("u_colour"), 0);
  glBindVertexArray(copy_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, copy_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(copy_rects_.size() * sizeof(float)), copy_rects_.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(copy_rects_.size() / 2));
  return 1;
}

int CpuSmoothingPass::upscale(GLuint window, ViewportPx to, float sharpness) {
  if (run_w_ <= 0 || run_h_ <= 0 || to.w <= 0 || to.h <= 0) return 0;
  upscaled_.resize(static_cast<std::size_t>(to.w) * static_cast<std::size_t>(to.h));
  ImageView in{smoothed_.data(), run_w_, run_h_};
  if (sharpness > 0 && run_top_ > 0) {
    // upscale.frag's lobe: −1/8 at sharpness 0 to −1/5 at 1.
    const float peak = -1.0f / (8.0f - 3.0f * std::min(sharpness, 1.0f));
    sharpened_.resize(smoothed_.size());
    const int mid = run_top_ / 2;
    std::thread upper([&] { sharpenRows(in, run_top_, run_sky_, sharpened_.data(), mid, run_top_, peak); });
    sharpenRows(in, run_top_, run_sky_, sharpened_.data(), 0, mid, peak);
    upper.join();
    in.pixels = sharpened_.data();
  }
  // Two halves of the rows, the upper on a thread of its own: the filter's threads are idle now.
  const int half = to.h / 2;
  std::thread upper([&] { upscaleBilinearRows(in, run_top_, run_sky_, upscaled_.data(), to.w, to.h, half, to.h, scratch_b_); });
  upscaleBilinearRows(in, run_top_, run_sky_, upscaled_.data(), to.w, to.h, 0, half, scratch_a_);
  upper.join();
  if (upscaled_w_ != to.w || upscaled_h_ != to.h) {
    upscaled_target_.make(to.w, to.h, GL_RGBA8, GL_NEAREST, false);
    upscaled_w_ = to.w, upscaled_h_ = to.h;
  }
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, upscaled_target_.texture());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, to.w, to.h, GL_RGBA, GL_UNSIGNED_BYTE, upscaled_.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, upscaled_target_.framebuffer());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, window);
  glBlitFramebuffer(0, 0, to.w, to.h, to.x, to.y, to.x + to.w, to.y + to.h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, window);
  return 1;
}

}  // namespace redline
