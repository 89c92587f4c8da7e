#include "render/software/smoothing_filter.h"

#include <algorithm>
#include <cmath>
#include <system_error>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace redline {

namespace {

// The shader's constants (renderer.cpp, kFxaaFragment), as float.
constexpr float kInv255 = 1.0f / 255.0f;  // unorm8 to float, as the sampler converts
constexpr float kLumaR = 0.299f, kLumaG = 0.587f, kLumaB = 0.114f;
constexpr float kEdgeMin = 0.0312f;    // below this luma range no pixel is an edge
constexpr float kEdgeShare = 0.125f;   // ... nor below this share of the brightest tap
constexpr float kRangeFloor = 1e-4f;   // keeps the sub-pixel term's division finite
constexpr std::uint32_t kAlpha = 0xff000000u;  // the pass writes alpha 1

float channel(std::uint32_t p, int k) {
  return static_cast<float>((p >> (8 * k)) & 255u) * kInv255;
}

float luma(std::uint32_t p) { return channel(p, 0) * kLumaR + channel(p, 1) * kLumaG + channel(p, 2) * kLumaB; }

// One pixel from its four neighbours: the shader's sums in its order, so that the AVX2 kernel
// below (the same operations, eight lanes at a time) gives the same bytes.
std::uint32_t smoothPixel(std::uint32_t m, std::uint32_t n, std::uint32_t s, std::uint32_t e, std::uint32_t w, float lm,
                          float ln, float ls, float le, float lw) {
  const float lo = std::min(lm, std::min(std::min(ln, ls), std::min(le, lw)));
  const float hi = std::max(lm, std::max(std::max(ln, ls), std::max(le, lw)));
  const float range = hi - lo;
  if (range < std::max(kEdgeMin, hi * kEdgeShare)) return m | kAlpha;
  float sub = std::fabs(0.25f * (ln + ls + le + lw) - lm) / std::max(range, kRangeFloor);
  sub = std::min(std::max(sub, 0.0f), 1.0f);
  sub = sub * sub * (3.0f - 2.0f * sub);
  const float amount = std::max(0.75f * sub * sub, 0.25f);
  const bool horizontal = std::fabs(ln + ls - 2.0f * lm) >= std::fabs(le + lw - 2.0f * lm);
  const float la = horizontal ? ln : le, lb = horizontal ? ls : lw;
  const std::uint32_t a = horizontal ? n : e, b = horizontal ? s : w;
  const std::uint32_t across = std::fabs(la - lm) >= std::fabs(lb - lm) ? a : b;
  std::uint32_t out = kAlpha;
  for (int k = 0; k < 3; ++k) {
    const float fm = channel(m, k), fa = channel(across, k);
    // mix(m, across, amount) as llvmpipe evaluates it, m + amount·(across − m); within 0..1.
    const float f = fm + (fa - fm) * amount;
    out |= static_cast<std::uint32_t>(std::nearbyint(f * 255.0f)) << (8 * k);
  }
  return out;
}

void lumaRowScalar(const std::uint32_t* p, float* l, int n) {
  for (int x = 0; x < n; ++x) l[x] = luma(p[x]);
}

// Rows above (y + 1), at (y) and below (y − 1) one row, pixels and lumas; clamped at the image's
// top and bottom by the caller.
struct Rows {
  const std::uint32_t *up, *mid, *down;
  const float *lup, *lmid, *ldown;
};

// Columns [x0, x1) of one row, each pixel's neighbours clamped to the row's ends.
void smoothRunScalar(const Rows& r, std::uint32_t* out, int x0, int x1, int width) {
  for (int x = x0; x < x1; ++x) {
    const int xe = std::min(x + 1, width - 1), xw = std::max(x - 1, 0);
    out[x] = smoothPixel(r.mid[x], r.up[x], r.down[x], r.mid[xe], r.mid[xw], r.lmid[x], r.lup[x], r.ldown[x],
                         r.lmid[xe], r.lmid[xw]);
  }
}

#if defined(__x86_64__)

__attribute__((target("avx2"))) void lumaRowAvx2(const std::uint32_t* p, float* l, int n) {
  const __m256i byte = _mm256_set1_epi32(255);
  const __m256 inv = _mm256_set1_ps(kInv255);
  const __m256 kr = _mm256_set1_ps(kLumaR), kg = _mm256_set1_ps(kLumaG), kb = _mm256_set1_ps(kLumaB);
  int x = 0;
  for (; x + 8 <= n; x += 8) {
    const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + x));
    const __m256 r = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_and_si256(v, byte)), inv);
    const __m256 g = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(v, 8), byte)), inv);
    const __m256 b = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(v, 16), byte)), inv);
    _mm256_storeu_ps(l + x, _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(r, kr), _mm256_mul_ps(g, kg)), _mm256_mul_ps(b, kb)));
  }
  lumaRowScalar(p + x, l + x, n - x);
}

__attribute__((target("avx2"))) __m256i load(const std::uint32_t* p) {
  return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
}

__attribute__((target("avx2"))) __m256 absPs(__m256 v) {
  return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), v);
}

__attribute__((target("avx2"))) __m256 channelPs(__m256i p, int shift) {
  const __m256i c = _mm256_and_si256(_mm256_srlv_epi32(p, _mm256_set1_epi32(shift)), _mm256_set1_epi32(255));
  return _mm256_mul_ps(_mm256_cvtepi32_ps(c), _mm256_set1_ps(kInv255));
}

// Columns [x0, x1) with 1 ≤ x0 and x1 ≤ width − 1: every neighbour inside the row, eight pixels
// at a time; the last few by smoothPixel.
__attribute__((target("avx2"))) void smoothRunAvx2(const Rows& r, std::uint32_t* out, int x0, int x1, int width) {
  const __m256i alpha = _mm256_set1_epi32(static_cast<int>(kAlpha));
  int x = x0;
  for (; x + 8 <= x1; x += 8) {
    const __m256 lm = _mm256_loadu_ps(r.lmid + x), ln = _mm256_loadu_ps(r.lup + x), ls = _mm256_loadu_ps(r.ldown + x);
    const __m256 le = _mm256_loadu_ps(r.lmid + x + 1), lw = _mm256_loadu_ps(r.lmid + x - 1);
    const __m256 lo = _mm256_min_ps(lm, _mm256_min_ps(_mm256_min_ps(ln, ls), _mm256_min_ps(le, lw)));
    const __m256 hi = _mm256_max_ps(lm, _mm256_max_ps(_mm256_max_ps(ln, ls), _mm256_max_ps(le, lw)));
    const __m256 range = _mm256_sub_ps(hi, lo);
    const __m256 threshold = _mm256_max_ps(_mm256_set1_ps(kEdgeMin), _mm256_mul_ps(hi, _mm256_set1_ps(kEdgeShare)));
    const __m256 edge = _mm256_cmp_ps(range, threshold, _CMP_GE_OQ);  // not (range < threshold)
    const __m256i pm = load(r.mid + x);
    if (_mm256_movemask_ps(edge) == 0) {  // No edge in the eight: each kept as it is.
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + x), _mm256_or_si256(pm, alpha));
      continue;
    }
    const __m256 sum = _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(ln, ls), le), lw);
    __m256 sub = _mm256_div_ps(absPs(_mm256_sub_ps(_mm256_mul_ps(_mm256_set1_ps(0.25f), sum), lm)),
                               _mm256_max_ps(range, _mm256_set1_ps(kRangeFloor)));
    sub = _mm256_min_ps(_mm256_max_ps(sub, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
    sub = _mm256_mul_ps(_mm256_mul_ps(sub, sub), _mm256_sub_ps(_mm256_set1_ps(3.0f), _mm256_mul_ps(_mm256_set1_ps(2.0f), sub)));
    const __m256 amount =
        _mm256_max_ps(_mm256_mul_ps(_mm256_mul_ps(_mm256_set1_ps(0.75f), sub), sub), _mm256_set1_ps(0.25f));
    const __m256 lm2 = _mm256_mul_ps(_mm256_set1_ps(2.0f), lm);
    const __m256 horizontal = _mm256_cmp_ps(absPs(_mm256_sub_ps(_mm256_add_ps(ln, ls), lm2)),
                                            absPs(_mm256_sub_ps(_mm256_add_ps(le, lw), lm2)), _CMP_GE_OQ);
    const __m256 la = _mm256_blendv_ps(le, ln, horizontal), lb = _mm256_blendv_ps(lw, ls, horizontal);
    const __m256 pick_a = _mm256_cmp_ps(absPs(_mm256_sub_ps(la, lm)), absPs(_mm256_sub_ps(lb, lm)), _CMP_GE_OQ);
    const __m256 a = _mm256_blendv_ps(_mm256_castsi256_ps(load(r.mid + x + 1)), _mm256_castsi256_ps(load(r.up + x)), horizontal);
    const __m256 b = _mm256_blendv_ps(_mm256_castsi256_ps(load(r.mid + x - 1)), _mm256_castsi256_ps(load(r.down + x)), horizontal);
    const __m256i across = _mm256_castps_si256(_mm256_blendv_ps(b, a, pick_a));
    __m256i mixed = alpha;
    for (int k = 0; k < 3; ++k) {
      const __m256 fm = channelPs(pm, 8 * k), fa = channelPs(across, 8 * k);
      const __m256 f = _mm256_add_ps(fm, _mm256_mul_ps(_mm256_sub_ps(fa, fm), amount));
      // cvtps rounds to nearest, ties to even, as std::nearbyint does in the default mode.
      const __m256i q = _mm256_cvtps_epi32(_mm256_mul_ps(f, _mm256_set1_ps(255.0f)));
      mixed = _mm256_or_si256(mixed, _mm256_sllv_epi32(q, _mm256_set1_epi32(8 * k)));
    }
    const __m256i kept = _mm256_or_si256(pm, alpha);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + x),
                        _mm256_castps_si256(_mm256_blendv_ps(_mm256_castsi256_ps(kept), _mm256_castsi256_ps(mixed), edge)));
  }
  smoothRunScalar(r, out, x, x1, width);
}

bool cpuHasAvx2() { return __builtin_cpu_supports("avx2"); }

#else

bool cpuHasAvx2() { return false; }
void lumaRowAvx2(const std::uint32_t* p, float* l, int n) { lumaRowScalar(p, l, n); }
void smoothRunAvx2(const Rows& r, std::uint32_t* out, int x0, int x1, int width) {
  smoothRunScalar(r, out, x0, x1, width);
}

#endif

}  // namespace

SmoothingFilter::SmoothingFilter(int threads, Kernel kernel)
    : vectorised_(kernel == Kernel::Best && cpuHasAvx2()) {
  const int n = std::max(threads, 1);
  luma_.resize(static_cast<std::size_t>(n));
  for (int i = 1; i < n; ++i) {
    try {
      workers_.emplace_back([this, i] { work(static_cast<std::size_t>(i)); });
    } catch (const std::system_error&) {
      break;  // No more threads to be had: the rows are shared among those there are.
    }
  }
}

SmoothingFilter::~SmoothingFilter() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : workers_) t.join();
}

int SmoothingFilter::rowsWritten(std::span<const SmoothingBand> bands, int width, int height) {
  int top = 0;
  for (const SmoothingBand& b : bands) {
    if (std::min(b.x1, width) > std::max(b.x0, 0)) top = std::max(top, b.top);
  }
  return std::clamp(top, 0, std::max(height, 0));
}

void SmoothingFilter::run(ImageView in, std::span<std::uint32_t> out, std::span<const SmoothingBand> bands,
                          std::uint32_t sky, std::span<std::uint8_t> changed, const RowSource& source) {
  const auto pixels = static_cast<std::size_t>(in.width) * static_cast<std::size_t>(in.height);
  const auto flags = static_cast<std::size_t>(changedSpans(in.width)) * static_cast<std::size_t>(in.height);
  if (in.width <= 0 || in.height <= 0 || out.size() < pixels || (!changed.empty() && changed.size() < flags)) return;
  const int top = rowsWritten(bands, in.width, in.height);
  begin(Job{in, out.data(), bands, sky, changed.empty() ? nullptr : changed.data(), top}, source ? 0 : in.height);
  if (source) {
    // This thread reads the rows in while the others smooth those already in, then joins them.
    const int needed = std::min(top + 1, in.height);
    for (int have = 0; have < needed;) {
      const int now = source(have);
      have = now > have ? std::min(now, in.height) : in.height;  // No progress: take what is there.
      {
        const std::lock_guard lock(mutex_);
        readable_ = have;
      }
      readable_changed_.notify_all();
    }
  }
  finish();
}

void SmoothingFilter::shareParts(int parts, const PartTask& task) {
  if (parts <= 0) return;
  Job job;
  job.task = &task;
  job.parts = parts;
  begin(job, 0);
  finish();
}

void SmoothingFilter::begin(const Job& job, int readable) {
  {
    const std::lock_guard lock(mutex_);
    job_ = job;
    next_chunk_.store(0);
    readable_ = readable;
    ++generation_;
    pending_ = static_cast<int>(workers_.size());
  }
  start_.notify_all();
}

void SmoothingFilter::finish() {
  doPart(job_, 0);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
}

void SmoothingFilter::doPart(const Job& job, std::size_t index) {
  if (job.task != nullptr) {
    takeParts(job, index);
  } else {
    share(job, index);
  }
}

void SmoothingFilter::takeParts(const Job& job, std::size_t index) {
  for (int p = next_chunk_.fetch_add(1); p < job.parts; p = next_chunk_.fetch_add(1)) {
    (*job.task)(p, static_cast<int>(index));
  }
}

void SmoothingFilter::work(std::size_t index) {
  std::uint64_t seen = 0;
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
    }
    doPart(job, index);
    const std::lock_guard lock(mutex_);
    if (--pending_ == 0) done_.notify_one();
  }
}

void SmoothingFilter::share(const Job& job, std::size_t index) {
  // Chunks of rows, taken in turn by whichever thread is free; a chunk waits for its rows (and
  // the one above, for the taps) to be readable.
  const int chunks = (job.top + kChunkRows - 1) / kChunkRows;
  for (int c = next_chunk_.fetch_add(1); c < chunks; c = next_chunk_.fetch_add(1)) {
    const int y0 = c * kChunkRows, y1 = std::min(y0 + kChunkRows, job.top);
    const int needed = std::min(y1 + 1, job.in.height);
    {
      std::unique_lock lock(mutex_);
      readable_changed_.wait(lock, [&] { return readable_ >= needed; });
    }
    rows(job, y0, y1, luma_[index]);
  }
}

void SmoothingFilter::rows(const Job& job, int y0, int y1, std::vector<float>& luma) const {
  const int w = job.in.width, h = job.in.height;
  const auto wz = static_cast<std::size_t>(w);
  // Three rows of luma in a ring, slot = row mod 3, each computed once as the rows advance.
  luma.resize(3 * wz);
  int held[3] = {-1, -1, -1};
  const auto lumaRow = [&](int y) -> const float* {
    float* row = luma.data() + static_cast<std::size_t>(y % 3) * wz;
    if (held[y % 3] != y) {
      const std::uint32_t* p = job.in.pixels + static_cast<std::size_t>(y) * wz;
      if (vectorised_) {
        lumaRowAvx2(p, row, w);
      } else {
        lumaRowScalar(p, row, w);
      }
      held[y % 3] = y;
    }
    return row;
  };
  // Row y's flags: which spans of its output differ from its input.
  const auto flagChanges = [&](int y) {
    if (job.changed == nullptr) return;
    const std::uint32_t* in = job.in.pixels + static_cast<std::size_t>(y) * wz;
    const std::uint32_t* out = job.out + static_cast<std::size_t>(y) * wz;
    std::uint8_t* flags = job.changed + static_cast<std::size_t>(y) * static_cast<std::size_t>(changedSpans(w));
    for (int x0 = 0, span = 0; x0 < w; x0 += kChangedSpanPx, ++span) {
      const int x1 = std::min(x0 + kChangedSpanPx, w);
      flags[span] = std::equal(out + x0, out + x1, in + x0) ? 0 : 1;
    }
  };
  // Every row here is below some band's top (rowsWritten), so each needs its taps' lumas.
  for (int y = y0; y < y1; ++y) {
    std::uint32_t* out = job.out + static_cast<std::size_t>(y) * wz;
    const int yu = std::min(y + 1, h - 1), yd = std::max(y - 1, 0);
    Rows r{};
    r.lup = lumaRow(yu);
    r.lmid = lumaRow(y);
    r.ldown = lumaRow(yd);
    r.up = job.in.pixels + static_cast<std::size_t>(yu) * wz;
    r.mid = job.in.pixels + static_cast<std::size_t>(y) * wz;
    r.down = job.in.pixels + static_cast<std::size_t>(yd) * wz;
    int covered = 0;  // Columns [0, covered) written: the bands are in order, left to right.
    for (const SmoothingBand& b : job.bands) {
      const int x0 = std::clamp(b.x0, 0, w), x1 = std::clamp(b.x1, x0, w);
      if (x0 > covered) std::fill(out + covered, out + x0, job.sky);
      if (y >= b.top) {
        std::fill(out + x0, out + x1, job.sky);
      } else if (vectorised_) {
        // The first and last columns clamp their neighbours: those by the scalar kernel.
        const int inner0 = std::max(x0, 1), inner1 = std::max(inner0, std::min(x1, w - 1));
        smoothRunScalar(r, out, x0, inner0, w);
        smoothRunAvx2(r, out, inner0, inner1, w);
        smoothRunScalar(r, out, inner1, x1, w);
      } else {
        smoothRunScalar(r, out, x0, x1, w);
      }
      covered = std::max(covered, x1);
    }
    if (covered < w) std::fill(out + covered, out + w, job.sky);
    flagChanges(y);
  }
}

}  // namespace redline
