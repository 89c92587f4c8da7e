#include "render/software/bilinear_upscale.h"

#include <algorithm>
#include <cmath>

namespace redline {

namespace {

constexpr std::uint32_t kLanes = 0x00ff00ffu;  // Two 8-bit channels, each in a 16-bit lane.

// a + (b − a)·w/256 per channel, w in [0, 256]: each lane's a·(256 − w) + b·w is at most
// 255·256 = 65,280, inside its 16 bits.
inline std::uint32_t lerp(std::uint32_t a, std::uint32_t b, std::uint32_t w) {
  const std::uint32_t v = 256 - w;
  const std::uint32_t rb = (((a & kLanes) * v + (b & kLanes) * w) >> 8) & kLanes;
  const std::uint32_t ga = ((((a >> 8) & kLanes) * v + ((b >> 8) & kLanes) * w) >> 8) & kLanes;
  return rb | (ga << 8);
}

// The first input texel and the weight of the next for output pixel o of n, from m inputs.
struct Tap {
  int i0 = 0, i1 = 0;
  std::uint32_t w = 0;
};
Tap tapFor(int o, int n, int m) {
  const double s = (o + 0.5) * static_cast<double>(m) / static_cast<double>(n) - 0.5;
  if (s <= 0) return {0, 0, 0};
  const int i0 = static_cast<int>(std::floor(s));
  if (i0 >= m - 1) return {m - 1, m - 1, 0};
  const auto w = static_cast<std::uint32_t>(std::lround((s - i0) * 256.0));
  return {i0, i0 + 1, std::min<std::uint32_t>(w, 256)};
}

}  // namespace

void upscaleBilinearRows(ImageView in, int in_rows, std::uint32_t sky, std::uint32_t* out, int out_w, int out_h,
                         int row0, int row1, std::vector<std::uint32_t>& row_scratch) {
  if (in.width <= 0 || in.height <= 0 || out_w <= 0 || out_h <= 0) return;
  // The horizontal taps, the same for every row.
  thread_local std::vector<Tap> x_taps;
  x_taps.resize(static_cast<std::size_t>(out_w));
  for (int x = 0; x < out_w; ++x) x_taps[static_cast<std::size_t>(x)] = tapFor(x, out_w, in.width);
  row_scratch.resize(static_cast<std::size_t>(in.width));
  const auto row = [&](int y) -> const std::uint32_t* {
    return y < in_rows ? in.pixels + static_cast<std::size_t>(y) * static_cast<std::size_t>(in.width) : nullptr;
  };
  for (int y = row0; y < row1; ++y) {
    const Tap ty = tapFor(y, out_h, in.height);
    const std::uint32_t* a = row(ty.i0);
    const std::uint32_t* b = row(ty.i1);
    std::uint32_t* dst = out + static_cast<std::size_t>(y) * static_cast<std::size_t>(out_w);
    if (a == nullptr && b == nullptr) {
      std::fill(dst, dst + out_w, sky);
      continue;
    }
    // Vertical: the two input rows blended once per input pixel (or one row as it is).
    const std::uint32_t* blended = a;
    if (ty.w != 0 || a == nullptr) {
      std::uint32_t* s = row_scratch.data();
      for (int x = 0; x < in.width; ++x) {
        const std::uint32_t p = a != nullptr ? a[x] : sky, q = b != nullptr ? b[x] : sky;
        s[x] = p == q ? p : lerp(p, q, ty.w);  // Most of a flat-shaded frame is runs of one colour.
      }
      blended = s;
    }
    for (int x = 0; x < out_w; ++x) {
      const Tap& t = x_taps[static_cast<std::size_t>(x)];
      const std::uint32_t p = blended[t.i0], q = blended[t.i1];
      dst[x] = p == q ? p : lerp(p, q, t.w);
    }
  }
}

namespace {

inline int channel(std::uint32_t p, int shift) { return static_cast<int>((p >> shift) & 0xffu); }
inline int luma(std::uint32_t p) { return (channel(p, 0) + 2 * channel(p, 8) + channel(p, 16)) >> 2; }

}  // namespace

void sharpenRows(ImageView in, int in_rows, std::uint32_t sky, std::uint32_t* out, int row0, int row1, float peak) {
  const int w = in.width;
  if (w <= 0) return;
  const auto rowAt = [&](int y) -> const std::uint32_t* {
    y = std::clamp(y, 0, in.height - 1);
    return y < in_rows ? in.pixels + static_cast<std::size_t>(y) * static_cast<std::size_t>(w) : nullptr;
  };
  // Three rows of luma (below, this, above), the sky's where a row is above in_rows.
  thread_local std::vector<int> luma_rows;
  luma_rows.resize(3 * static_cast<std::size_t>(w));
  const int sky_luma = luma(sky);
  const auto fill = [&](int* l, const std::uint32_t* r) {
    if (r == nullptr) {
      std::fill(l, l + w, sky_luma);
    } else {
      for (int x = 0; x < w; ++x) l[x] = luma(r[x]);
    }
  };
  int* lb = luma_rows.data();
  int* lc = lb + w;
  int* la = lc + w;
  const int last = std::min(row1, in_rows);
  if (row0 < last) {
    fill(lb, rowAt(row0 - 1));
    fill(lc, rowAt(row0));
  }
  for (int y = row0; y < last; ++y) {
    const std::uint32_t* below = rowAt(y - 1);
    const std::uint32_t* here = rowAt(y);
    const std::uint32_t* above = rowAt(y + 1);
    fill(la, above);
    std::uint32_t* dst = out + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x) {
      const int xl = x > 0 ? x - 1 : 0, xr = x + 1 < w ? x + 1 : w - 1;
      const int c_l = lc[x], n_l = la[x], s_l = lb[x], e_l = lc[xr], o_l = lc[xl];
      const int mn = std::min(std::min(std::min(c_l, n_l), std::min(s_l, e_l)), o_l);
      const int mx = std::max(std::max(std::max(c_l, n_l), std::max(s_l, e_l)), o_l);
      const std::uint32_t c = here[x];
      if (mx - mn <= 2) {
        dst[x] = c;
        continue;
      }
      const std::uint32_t n = above != nullptr ? above[x] : sky, s = below != nullptr ? below[x] : sky;
      const std::uint32_t e = here[xr], o = here[xl];
      // upscale.frag's amplitude, in 0..255 levels: sqrt(clamp(min(mn, 255 − mx) / mx, 0, 1)).
      const float amp = std::sqrt(std::clamp(static_cast<float>(std::min(mn, 255 - mx)) / static_cast<float>(std::max(mx, 1)),
                                             0.0f, 1.0f));
      const float lobe = amp * peak;
      const float inv = 1.0f / (1.0f + 4.0f * lobe);
      std::uint32_t px = c & 0xff000000u;
      for (const int shift : {0, 8, 16}) {
        const float v = (static_cast<float>(channel(c, shift)) +
                         lobe * static_cast<float>(channel(n, shift) + channel(s, shift) + channel(e, shift) + channel(o, shift))) *
                        inv;
        px |= static_cast<std::uint32_t>(std::clamp(static_cast<int>(v + 0.5f), 0, 255)) << shift;
      }
      dst[x] = px;
    }
    std::swap(lb, lc);  // This row becomes the one below, the one above this.
    std::swap(lc, la);
  }
}

}  // namespace redline
