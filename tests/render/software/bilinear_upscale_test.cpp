#include "render/software/bilinear_upscale.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace redline {
namespace {

constexpr std::uint32_t grey(std::uint32_t v) { return 0xff000000u | v | (v << 8) | (v << 16); }
std::uint32_t red(std::uint32_t p) { return p & 0xffu; }

std::vector<std::uint32_t> upscale(const std::vector<std::uint32_t>& in, int w, int h, int rows, std::uint32_t sky,
                                   int out_w, int out_h) {
  std::vector<std::uint32_t> out(static_cast<std::size_t>(out_w * out_h), 0), scratch;
  upscaleBilinearRows(ImageView{in.data(), w, h}, rows, sky, out.data(), out_w, out_h, 0, out_h, scratch);
  return out;
}

TEST(BilinearUpscale, AFlatImageStaysFlat) {
  const std::vector<std::uint32_t> in(6 * 4, 0xff336699u);
  for (const std::uint32_t p : upscale(in, 6, 4, 4, grey(0), 13, 9)) EXPECT_EQ(p, 0xff336699u);
}

TEST(BilinearUpscale, TwiceAsWideSamplesAtGlLinearsPlaces) {
  // Two texels, 0 and 200, to four pixels: GL_LINEAR takes them at (o + ½)·2/4 − ½ = −¼, ¼, ¾, 1¼:
  // clamped 0, a quarter of the way, three quarters, clamped 200.
  const std::vector<std::uint32_t> in{grey(0), grey(200)};
  const std::vector<std::uint32_t> out = upscale(in, 2, 1, 1, grey(0), 4, 1);
  EXPECT_EQ(red(out[0]), 0u);
  EXPECT_EQ(red(out[1]), 50u);
  EXPECT_EQ(red(out[2]), 150u);
  EXPECT_EQ(red(out[3]), 200u);
  EXPECT_EQ(out[2] >> 24, 0xffu);  // Alpha kept.
}

TEST(BilinearUpscale, RowsAboveTheSmoothedOnesAreSky) {
  // Four rows, the lower two drawn (rows 0 and 1, row 0 at the bottom), the upper two left stale.
  std::vector<std::uint32_t> in{grey(10), grey(10), grey(10), grey(10), grey(77), grey(77), grey(77), grey(77)};
  const std::uint32_t sky = grey(240);
  const std::vector<std::uint32_t> out = upscale(in, 2, 4, 2, sky, 4, 8);
  EXPECT_EQ(out[0], grey(10));           // The bottom row: drawn.
  EXPECT_EQ(out[7 * 4 + 1], sky);        // The top row: the sky, not the stale 77.
  EXPECT_EQ(out[6 * 4 + 2], sky);
}

TEST(BilinearUpscale, SharpeningLeavesFlatPixelsAndSteepensAnEdge) {
  // A soft step 60 → 120 → 180 across five columns, three rows alike.
  const int w = 5, h = 3;
  std::vector<std::uint32_t> in;
  for (int y = 0; y < h; ++y) {
    for (const std::uint32_t v : {60u, 60u, 120u, 180u, 180u}) in.push_back(grey(v));
  }
  std::vector<std::uint32_t> out(in.size(), 0);
  sharpenRows(ImageView{in.data(), w, h}, h, grey(0), out.data(), 0, h, -1.0f / 6.5f);
  EXPECT_EQ(out[0], in[0]);   // Its taps all 60: copied.
  // Beside the middle, the lobe pushes each side away from it: the step steeper, within 0..255.
  EXPECT_LT(red(out[1 * w + 1]), 60u);
  EXPECT_GT(red(out[1 * w + 3]), 180u);
  EXPECT_EQ(red(out[1 * w + 2]), 120u);  // The middle's neighbours sum to 4 × 120: unchanged.
}

TEST(BilinearUpscale, TheAvx2KernelsGiveTheScalarCodesBytes) {
  // Random pixels (runs of one colour too, as a flat-shaded frame has), every render scale the
  // settings allow and some odd sizes, the top rows sky or not: the vector code (where the CPU has
  // AVX2) against the scalar reference, byte for byte, in both the stretch and the sharpening.
  std::mt19937 rng(17);
  const std::uint32_t sky = 0xffe6bf9eu;
  for (const auto& [w, h, out_w, out_h] : std::vector<std::array<int, 4>>{
           {960, 540, 1280, 720}, {320, 180, 1280, 720}, {1279, 719, 1280, 720}, {37, 11, 50, 23}, {3, 3, 9, 7},
           {640, 360, 1280, 720}, {1, 1, 8, 8}, {17, 9, 17, 9}}) {
    std::vector<std::uint32_t> in(static_cast<std::size_t>(w * h));
    for (std::size_t i = 0; i < in.size(); ++i) {
      in[i] = (i > 0 && rng() % 4 != 0) ? in[i - 1] : static_cast<std::uint32_t>(rng());
    }
    for (const int rows : {h, h / 2}) {
      std::vector<std::uint32_t> best(static_cast<std::size_t>(out_w * out_h), 1), scalar(best.size(), 2), scratch;
      const ImageView view{in.data(), w, h};
      upscaleBilinearRows(view, rows, sky, best.data(), out_w, out_h, 0, out_h, scratch, UpscaleKernel::Best);
      upscaleBilinearRows(view, rows, sky, scalar.data(), out_w, out_h, 0, out_h, scratch, UpscaleKernel::Scalar);
      ASSERT_EQ(best, scalar) << w << "x" << h << " to " << out_w << "x" << out_h << ", rows " << rows;
      for (const float peak : {-1.0f / 8.0f, -1.0f / 5.0f}) {
        std::vector<std::uint32_t> sharp_best(in.size(), 1), sharp_scalar(in.size(), 1);
        sharpenRows(view, rows, sky, sharp_best.data(), 0, h, peak, UpscaleKernel::Best);
        sharpenRows(view, rows, sky, sharp_scalar.data(), 0, h, peak, UpscaleKernel::Scalar);
        ASSERT_EQ(sharp_best, sharp_scalar) << w << "x" << h << ", rows " << rows << ", peak " << peak;
        // In bands, as the CPU pass shares them among its threads: the same rows.
        std::vector<std::uint32_t> banded(in.size(), 1);
        for (int y0 = 0; y0 < h; y0 += 5) sharpenRows(view, rows, sky, banded.data(), y0, std::min(y0 + 5, h), peak);
        ASSERT_EQ(banded, sharp_scalar) << w << "x" << h << ", rows " << rows;
      }
    }
  }
}

TEST(BilinearUpscale, TheWindowsLayoutIsTheSamePixelsTopRowFirstInBgra) {
  // The CPU pass uploads the stretch in the window's layout; flipped back and with R and B swapped
  // back it must be the GL rows' image, sky rows and all, from either kernel.
  std::mt19937 rng(5);
  const std::uint32_t sky = 0xffe6bf9eu;
  const int w = 61, h = 35, out_w = 81, out_h = 47;
  std::vector<std::uint32_t> in(static_cast<std::size_t>(w * h));
  for (std::uint32_t& p : in) p = static_cast<std::uint32_t>(rng());
  for (const UpscaleKernel kernel : {UpscaleKernel::Best, UpscaleKernel::Scalar}) {
    std::vector<std::uint32_t> gl(static_cast<std::size_t>(out_w * out_h)), window(gl.size()), scratch;
    const ImageView view{in.data(), w, h};
    upscaleBilinearRows(view, h - 9, sky, gl.data(), out_w, out_h, 0, out_h, scratch, kernel, UpscaleLayout::GlRows);
    upscaleBilinearRows(view, h - 9, sky, window.data(), out_w, out_h, 0, out_h, scratch, kernel, UpscaleLayout::WindowRows);
    for (int y = 0; y < out_h; ++y) {
      for (int x = 0; x < out_w; ++x) {
        const std::uint32_t p = window[static_cast<std::size_t>((out_h - 1 - y) * out_w + x)];
        const std::uint32_t back = (p & 0xff00ff00u) | ((p >> 16) & 0xffu) | ((p & 0xffu) << 16);
        ASSERT_EQ(back, gl[static_cast<std::size_t>(y * out_w + x)]) << x << ", " << y;
      }
    }
  }
}

}  // namespace
}  // namespace redline
