#include "render/software/bilinear_upscale.h"

#include <gtest/gtest.h>

#include <cstdint>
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

}  // namespace
}  // namespace redline
