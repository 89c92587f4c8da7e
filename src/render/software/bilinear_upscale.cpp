#include "render/software/bilinear_upscale.h"

#include <algorithm>
#include <cmath>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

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

// The horizontal taps of an output row, the same for every row: kept on each thread between calls
// (the CPU pass calls once a band of rows, every frame) and made again only for other sizes. As
// arrays for the AVX2 kernel's loads too: for each block of eight output pixels, the first input
// texel it reads (`base`), and each pixel's two texels counted from there where they all lie in the
// eight from `base` (`fits`; at any render scale up to 7/8, they do).
struct RowTaps {
  int out_w = -1, in_w = -1;
  std::vector<Tap> taps;
  std::vector<std::int32_t> i0, i1, w, rel0, rel1;  // per output pixel
  std::vector<std::int32_t> base;                   // per block of eight
  std::vector<std::uint8_t> fits;                   // per block of eight
};

const RowTaps& rowTapsFor(int out_w, int in_w) {
  thread_local RowTaps t;
  if (t.out_w == out_w && t.in_w == in_w) return t;
  t.out_w = out_w, t.in_w = in_w;
  const auto n = static_cast<std::size_t>(out_w);
  t.taps.resize(n);
  t.i0.resize(n), t.i1.resize(n), t.w.resize(n), t.rel0.resize(n), t.rel1.resize(n);
  for (std::size_t x = 0; x < n; ++x) {
    t.taps[x] = tapFor(static_cast<int>(x), out_w, in_w);
    t.i0[x] = t.taps[x].i0, t.i1[x] = t.taps[x].i1, t.w[x] = static_cast<std::int32_t>(t.taps[x].w);
  }
  t.base.assign(n / 8, 0);
  t.fits.assign(n / 8, 0);
  for (std::size_t b = 0; b < n / 8; ++b) {
    const std::int32_t base = t.i0[8 * b];
    bool fits = base + 8 <= in_w;
    for (std::size_t k = 8 * b; k < 8 * b + 8; ++k) {
      t.rel0[k] = t.i0[k] - base, t.rel1[k] = t.i1[k] - base;
      fits = fits && t.rel0[k] >= 0 && t.rel1[k] < 8;
    }
    t.base[b] = base;
    t.fits[b] = fits ? 1 : 0;
  }
  return t;
}

// RGBA to BGRA: the red and blue bytes swapped.
inline std::uint32_t swapRedBlue(std::uint32_t p) { return (p & 0xff00ff00u) | ((p >> 16) & 0xffu) | ((p & 0xffu) << 16); }

// Columns [x0, x1) of one output row from its blended input row; `bgra`: stored R and B swapped.
void horizontalScalar(const std::uint32_t* blended, const RowTaps& t, std::uint32_t* dst, int x0, int x1, bool bgra) {
  for (int x = x0; x < x1; ++x) {
    const Tap& tap = t.taps[static_cast<std::size_t>(x)];
    const std::uint32_t p = blended[tap.i0], q = blended[tap.i1];
    const std::uint32_t v = p == q ? p : lerp(p, q, tap.w);
    dst[x] = bgra ? swapRedBlue(v) : v;
  }
}

// Columns [x0, x1) of the two input rows blended by w (a row absent reads as the sky).
void verticalScalar(const std::uint32_t* a, const std::uint32_t* b, std::uint32_t sky, std::uint32_t w,
                    std::uint32_t* s, int x0, int x1) {
  for (int x = x0; x < x1; ++x) {
    const std::uint32_t p = a != nullptr ? a[x] : sky, q = b != nullptr ? b[x] : sky;
    s[x] = p == q ? p : lerp(p, q, w);  // Most of a flat-shaded frame is runs of one colour.
  }
}

inline int channel(std::uint32_t p, int shift) { return static_cast<int>((p >> shift) & 0xffu); }
inline int luma(std::uint32_t p) { return (channel(p, 0) + 2 * channel(p, 8) + channel(p, 16)) >> 2; }

// The rows about one being sharpened: pixels (any may be null: the sky) and lumas.
struct SharpenRows {
  const std::uint32_t *below, *here, *above;
  const int *lb, *lc, *la;
  std::uint32_t sky;
};

// Columns [x0, x1) of one sharpened row, each pixel's neighbours clamped to the row's ends.
void sharpenScalar(const SharpenRows& r, std::uint32_t* dst, int x0, int x1, int w, float peak) {
  for (int x = x0; x < x1; ++x) {
    const int xl = x > 0 ? x - 1 : 0, xr = x + 1 < w ? x + 1 : w - 1;
    const int c_l = r.lc[x], n_l = r.la[x], s_l = r.lb[x], e_l = r.lc[xr], o_l = r.lc[xl];
    const int mn = std::min(std::min(std::min(c_l, n_l), std::min(s_l, e_l)), o_l);
    const int mx = std::max(std::max(std::max(c_l, n_l), std::max(s_l, e_l)), o_l);
    const std::uint32_t c = r.here[x];
    if (mx - mn <= 2) {
      dst[x] = c;
      continue;
    }
    const std::uint32_t n = r.above != nullptr ? r.above[x] : r.sky, s = r.below != nullptr ? r.below[x] : r.sky;
    const std::uint32_t e = r.here[xr], o = r.here[xl];
    // upscale.frag's amplitude, in 0..255 levels: sqrt(clamp(min(mn, 255 − mx) / mx, 0, 1)).
    const float amp = std::sqrt(
        std::clamp(static_cast<float>(std::min(mn, 255 - mx)) / static_cast<float>(std::max(mx, 1)), 0.0f, 1.0f));
    const float lobe = amp * peak;
    const float inv = 1.0f / (1.0f + 4.0f * lobe);
    std::uint32_t px = c & 0xff000000u;
    for (const int shift : {0, 8, 16}) {
      const float v = (static_cast<float>(channel(c, shift)) +
                       lobe * static_cast<float>(channel(n, shift) + channel(s, shift) + channel(e, shift) +
                                                 channel(o, shift))) *
                      inv;
      px |= static_cast<std::uint32_t>(std::clamp(static_cast<int>(v + 0.5f), 0, 255)) << shift;
    }
    dst[x] = px;
  }
}

void lumaRowScalar(const std::uint32_t* p, int* l, int n) {
  for (int x = 0; x < n; ++x) l[x] = luma(p[x]);
}

#if defined(__x86_64__)

bool cpuHasAvx2() { return __builtin_cpu_supports("avx2"); }

__attribute__((target("avx2"))) inline __m256i load8(const void* p) {
  return _mm256_loadu_si256(static_cast<const __m256i*>(p));
}

// lerp() for eight pixels, w (0..256) a pixel in 32-bit lanes: the same per-channel sums in 16-bit
// lanes, (a·(256 − w) + b·w) >> 8, so the same bytes.
__attribute__((target("avx2"))) inline __m256i lerp8(__m256i a, __m256i b, __m256i w) {
  const __m256i zero = _mm256_setzero_si256();
  const __m256i v = _mm256_sub_epi32(_mm256_set1_epi32(256), w);
  // Each pixel's weight in both 16-bit halves of its word, then spread over its four channels in
  // the order unpack{lo,hi}_epi8 puts them (pixels 0, 1 | 2, 3 of each 128-bit half).
  const __m256i wp = _mm256_or_si256(w, _mm256_slli_epi32(w, 16)), vp = _mm256_or_si256(v, _mm256_slli_epi32(v, 16));
  const __m256i wlo = _mm256_unpacklo_epi32(wp, wp), whi = _mm256_unpackhi_epi32(wp, wp);
  const __m256i vlo = _mm256_unpacklo_epi32(vp, vp), vhi = _mm256_unpackhi_epi32(vp, vp);
  const __m256i lo = _mm256_srli_epi16(_mm256_add_epi16(_mm256_mullo_epi16(_mm256_unpacklo_epi8(a, zero), vlo),
                                                        _mm256_mullo_epi16(_mm256_unpacklo_epi8(b, zero), wlo)),
                                       8);
  const __m256i hi = _mm256_srli_epi16(_mm256_add_epi16(_mm256_mullo_epi16(_mm256_unpackhi_epi8(a, zero), vhi),
                                                        _mm256_mullo_epi16(_mm256_unpackhi_epi8(b, zero), whi)),
                                       8);
  return _mm256_packus_epi16(lo, hi);
}

__attribute__((target("avx2"))) void verticalAvx2(const std::uint32_t* a, const std::uint32_t* b, std::uint32_t sky,
                                                  std::uint32_t w, std::uint32_t* s, int n) {
  const __m256i sky8 = _mm256_set1_epi32(static_cast<int>(sky)), w8 = _mm256_set1_epi32(static_cast<int>(w));
  int x = 0;
  for (; x + 8 <= n; x += 8) {
    const __m256i p = a != nullptr ? load8(a + x) : sky8, q = b != nullptr ? load8(b + x) : sky8;
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(s + x), lerp8(p, q, w8));
  }
  verticalScalar(a, b, sky, w, s, x, n);
}

__attribute__((target("avx2"))) void horizontalAvx2(const std::uint32_t* blended, const RowTaps& t, std::uint32_t* dst,
                                                    int out_w, bool bgra) {
  // Each word's bytes 2, 1, 0, 3 (B, G, R, A) where bgra, else as they are.
  const __m256i order = bgra ? _mm256_setr_epi8(2, 1, 0, 3, 6, 5, 4, 7, 10, 9, 8, 11, 14, 13, 12, 15, 2, 1, 0, 3, 6, 5, 4,
                                                7, 10, 9, 8, 11, 14, 13, 12, 15)
                             : _mm256_setr_epi8(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 0, 1, 2, 3, 4, 5, 6,
                                                7, 8, 9, 10, 11, 12, 13, 14, 15);
  int x = 0;
  for (std::size_t block = 0; x + 8 <= out_w; x += 8, ++block) {
    __m256i p, q;
    if (t.fits[block] != 0) {
      // The block's texels are all in the eight from its base: one load, two permutes.
      const __m256i window = load8(blended + t.base[block]);
      p = _mm256_permutevar8x32_epi32(window, load8(t.rel0.data() + x));
      q = _mm256_permutevar8x32_epi32(window, load8(t.rel1.data() + x));
    } else {
      p = _mm256_i32gather_epi32(reinterpret_cast<const int*>(blended), load8(t.i0.data() + x), 4);
      q = _mm256_i32gather_epi32(reinterpret_cast<const int*>(blended), load8(t.i1.data() + x), 4);
    }
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + x), _mm256_shuffle_epi8(lerp8(p, q, load8(t.w.data() + x)), order));
  }
  horizontalScalar(blended, t, dst, x, out_w, bgra);
}

__attribute__((target("avx2"))) void lumaRowAvx2(const std::uint32_t* p, int* l, int n) {
  const __m256i byte = _mm256_set1_epi32(255);
  int x = 0;
  for (; x + 8 <= n; x += 8) {
    const __m256i v = load8(p + x);
    const __m256i r = _mm256_and_si256(v, byte), g = _mm256_and_si256(_mm256_srli_epi32(v, 8), byte);
    const __m256i b = _mm256_and_si256(_mm256_srli_epi32(v, 16), byte);
    const __m256i sum = _mm256_add_epi32(_mm256_add_epi32(r, _mm256_slli_epi32(g, 1)), b);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(l + x), _mm256_srli_epi32(sum, 2));
  }
  lumaRowScalar(p + x, l + x, n - x);
}

__attribute__((target("avx2"))) inline __m256i channel8(__m256i p, int shift) {
  return _mm256_and_si256(_mm256_srlv_epi32(p, _mm256_set1_epi32(shift)), _mm256_set1_epi32(255));
}

// Columns [x0, x1), 1 ≤ x0 and x1 ≤ w − 1 (no clamping), eight at a time: sharpenScalar's integer
// sums and its float operations in its order, so the same bytes; the last few by it.
__attribute__((target("avx2"))) void sharpenAvx2(const SharpenRows& r, const std::uint32_t* below,
                                                 const std::uint32_t* above, std::uint32_t* dst, int x0, int x1, int w,
                                                 float peak) {
  const __m256i two = _mm256_set1_epi32(2), full = _mm256_set1_epi32(255), one = _mm256_set1_epi32(1);
  const __m256i alpha = _mm256_set1_epi32(static_cast<int>(0xff000000u));
  const __m256 peak8 = _mm256_set1_ps(peak), half = _mm256_set1_ps(0.5f);
  int x = x0;
  for (; x + 8 <= x1; x += 8) {
    const __m256i c_l = load8(r.lc + x), n_l = load8(r.la + x), s_l = load8(r.lb + x);
    const __m256i e_l = load8(r.lc + x + 1), o_l = load8(r.lc + x - 1);
    const __m256i mn = _mm256_min_epi32(_mm256_min_epi32(_mm256_min_epi32(c_l, n_l), _mm256_min_epi32(s_l, e_l)), o_l);
    const __m256i mx = _mm256_max_epi32(_mm256_max_epi32(_mm256_max_epi32(c_l, n_l), _mm256_max_epi32(s_l, e_l)), o_l);
    const __m256i sharp = _mm256_cmpgt_epi32(_mm256_sub_epi32(mx, mn), two);
    const __m256i c = load8(r.here + x);
    if (_mm256_movemask_epi8(sharp) == 0) {  // All eight flat: copied.
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + x), c);
      continue;
    }
    const __m256i n = load8(above + x), s = load8(below + x), e = load8(r.here + x + 1), o = load8(r.here + x - 1);
    const __m256 ratio = _mm256_div_ps(_mm256_cvtepi32_ps(_mm256_min_epi32(mn, _mm256_sub_epi32(full, mx))),
                                       _mm256_cvtepi32_ps(_mm256_max_epi32(mx, one)));
    const __m256 amp = _mm256_sqrt_ps(_mm256_min_ps(_mm256_max_ps(ratio, _mm256_setzero_ps()), _mm256_set1_ps(1.0f)));
    const __m256 lobe = _mm256_mul_ps(amp, peak8);
    const __m256 inv = _mm256_div_ps(_mm256_set1_ps(1.0f), _mm256_add_ps(_mm256_set1_ps(1.0f), _mm256_mul_ps(_mm256_set1_ps(4.0f), lobe)));
    __m256i px = _mm256_and_si256(c, alpha);
    for (const int shift : {0, 8, 16}) {
      const __m256i sum = _mm256_add_epi32(_mm256_add_epi32(_mm256_add_epi32(channel8(n, shift), channel8(s, shift)),
                                                            channel8(e, shift)),
                                           channel8(o, shift));
      const __m256 v = _mm256_mul_ps(
          _mm256_add_ps(_mm256_cvtepi32_ps(channel8(c, shift)), _mm256_mul_ps(lobe, _mm256_cvtepi32_ps(sum))), inv);
      // static_cast<int>(v + 0.5f): truncation, then clamped to 0..255.
      const __m256i q = _mm256_min_epi32(_mm256_max_epi32(_mm256_cvttps_epi32(_mm256_add_ps(v, half)),
                                                          _mm256_setzero_si256()),
                                         full);
      px = _mm256_or_si256(px, _mm256_sllv_epi32(q, _mm256_set1_epi32(shift)));
    }
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + x), _mm256_blendv_epi8(c, px, sharp));
  }
  sharpenScalar(r, dst, x, x1, w, peak);
}

#else

bool cpuHasAvx2() { return false; }
void verticalAvx2(const std::uint32_t* a, const std::uint32_t* b, std::uint32_t sky, std::uint32_t w, std::uint32_t* s,
                  int n) {
  verticalScalar(a, b, sky, w, s, 0, n);
}
void horizontalAvx2(const std::uint32_t* blended, const RowTaps& t, std::uint32_t* dst, int out_w, bool bgra) {
  horizontalScalar(blended, t, dst, 0, out_w, bgra);
}
void lumaRowAvx2(const std::uint32_t* p, int* l, int n) { lumaRowScalar(p, l, n); }
void sharpenAvx2(const SharpenRows& r, const std::uint32_t*, const std::uint32_t*, std::uint32_t* dst, int x0, int x1,
                 int w, float peak) {
  sharpenScalar(r, dst, x0, x1, w, peak);
}

#endif

bool vectorised(UpscaleKernel kernel) {
  static const bool avx2 = cpuHasAvx2();
  return kernel == UpscaleKernel::Best && avx2;
}

}  // namespace

void upscaleBilinearRows(ImageView in, int in_rows, std::uint32_t sky, std::uint32_t* out, int out_w, int out_h,
                         int row0, int row1, std::vector<std::uint32_t>& row_scratch, UpscaleKernel kernel,
                         UpscaleLayout layout) {
  if (in.width <= 0 || in.height <= 0 || out_w <= 0 || out_h <= 0) return;
  const bool vector = vectorised(kernel);
  const bool window = layout == UpscaleLayout::WindowRows;
  const std::uint32_t sky_out = window ? swapRedBlue(sky) : sky;
  const RowTaps& taps = rowTapsFor(out_w, in.width);
  row_scratch.resize(static_cast<std::size_t>(in.width));
  const auto row = [&](int y) -> const std::uint32_t* {
    return y < in_rows ? in.pixels + static_cast<std::size_t>(y) * static_cast<std::size_t>(in.width) : nullptr;
  };
  for (int y = row0; y < row1; ++y) {
    const Tap ty = tapFor(y, out_h, in.height);
    const std::uint32_t* a = row(ty.i0);
    const std::uint32_t* b = row(ty.i1);
    std::uint32_t* dst = out + static_cast<std::size_t>(window ? out_h - 1 - y : y) * static_cast<std::size_t>(out_w);
    if (a == nullptr && b == nullptr) {
      std::fill(dst, dst + out_w, sky_out);
      continue;
    }
    // Vertical: the two input rows blended once per input pixel (or one row as it is).
    const std::uint32_t* blended = a;
    if (ty.w != 0 || a == nullptr) {
      std::uint32_t* s = row_scratch.data();
      if (vector) {
        verticalAvx2(a, b, sky, ty.w, s, in.width);
      } else {
        verticalScalar(a, b, sky, ty.w, s, 0, in.width);
      }
      blended = s;
    }
    if (vector) {
      horizontalAvx2(blended, taps, dst, out_w, window);
    } else {
      horizontalScalar(blended, taps, dst, 0, out_w, window);
    }
  }
}

void sharpenRows(ImageView in, int in_rows, std::uint32_t sky, std::uint32_t* out, int row0, int row1, float peak,
                 UpscaleKernel kernel) {
  const int w = in.width;
  if (w <= 0) return;
  const bool vector = vectorised(kernel);
  const auto rowAt = [&](int y) -> const std::uint32_t* {
    y = std::clamp(y, 0, in.height - 1);
    return y < in_rows ? in.pixels + static_cast<std::size_t>(y) * static_cast<std::size_t>(w) : nullptr;
  };
  // Three rows of luma (below, this, above), the sky's where a row is above in_rows; and a row of
  // sky for the vector kernel's loads there.
  thread_local std::vector<int> luma_rows;
  thread_local std::vector<std::uint32_t> sky_row;
  luma_rows.resize(3 * static_cast<std::size_t>(w));
  if (vector) sky_row.assign(static_cast<std::size_t>(w), sky);
  const int sky_luma = luma(sky);
  const auto fill = [&](int* l, const std::uint32_t* r) {
    if (r == nullptr) {
      std::fill(l, l + w, sky_luma);
    } else if (vector) {
      lumaRowAvx2(r, l, w);
    } else {
      lumaRowScalar(r, l, w);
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
    const SharpenRows r{rowAt(y - 1), rowAt(y), rowAt(y + 1), lb, lc, la, sky};
    fill(la, r.above);
    std::uint32_t* dst = out + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    if (vector && w > 2) {
      // The first and last columns clamp their neighbours: those by the scalar code.
      sharpenScalar(r, dst, 0, 1, w, peak);
      sharpenAvx2(r, r.below != nullptr ? r.below : sky_row.data(), r.above != nullptr ? r.above : sky_row.data(), dst,
                  1, w - 1, w, peak);
      sharpenScalar(r, dst, w - 1, w, w, peak);
    } else {
      sharpenScalar(r, dst, 0, w, w, peak);
    }
    std::swap(lb, lc);  // This row becomes the one below, the one above this.
    std::swap(lc, la);
  }
}

}  // namespace redline
