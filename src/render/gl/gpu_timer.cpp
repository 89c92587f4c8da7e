#include "render/gl/gpu_timer.h"

#include <algorithm>

namespace redline {

const char* gpuPassName(GpuPass pass) {
  switch (pass) {
    case GpuPass::Shadow: return "shadow";
    case GpuPass::Opaque: return "opaque";
    case GpuPass::Sky: return "sky";
    case GpuPass::Transparent: return "transparent";
    case GpuPass::Post: return "post";
    case GpuPass::Effects: return "effects";
    case GpuPass::Upscale: return "upscale";
    case GpuPass::Count: break;
  }
  return "?";
}

GpuTimer::GpuTimer() {
  available_ = epoxy_gl_version() >= 33 || epoxy_has_gl_extension("GL_ARB_timer_query");
  if (!available_) return;
  for (Frame& f : frames_) glGenQueries(static_cast<GLsizei>(f.queries.size()), f.queries.data());
}

GpuTimer::~GpuTimer() {
  if (!available_) return;
  for (Frame& f : frames_) glDeleteQueries(static_cast<GLsizei>(f.queries.size()), f.queries.data());
}

bool plausibleGpuFrame(const GpuFrameTimes& times, double cpu_span_ms) {
  // Each pass on its own, not their sum: on a tiled rasteriser (llvmpipe) the passes of one frame
  // overlap in time (each thread runs its tiles' commands in order, the threads side by side), so
  // their sum can be longer than the frame; no one pass can be.
  if (!(times.total_ms >= 0)) return false;
  return std::all_of(times.pass_ms.begin(), times.pass_ms.end(), [&](double ms) { return ms <= cpu_span_ms; });
}

bool GpuTimer::collect(Frame& f, bool wait) {
  if (!f.pending) return false;
  for (std::size_t p = 0; p < kGpuPasses; ++p) {
    if (!f.used[p] || wait) continue;
    GLint ready = 0;
    glGetQueryObjectiv(f.queries[p], GL_QUERY_RESULT_AVAILABLE, &ready);
    if (ready == 0) return false;
  }
  GpuFrameTimes times;
  for (std::size_t p = 0; p < kGpuPasses; ++p) {
    double ms = -1;  // Not drawn this frame.
    if (f.used[p]) {
      GLuint64 ns = 0;
      glGetQueryObjectui64v(f.queries[p], GL_QUERY_RESULT, &ns);
      ms = static_cast<double>(ns) * 1e-6;
    }
    times.pass_ms[p] = ms;
    times.total_ms += std::max(ms, 0.0);
  }
  // Read after the results: with `wait` the reads above block until the GPU is done.
  const double span_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f.begun).count();
  f.pending = false;
  f.used.fill(false);
  if (!plausibleGpuFrame(times, span_ms)) {
    ++rejected_;
    return true;
  }
  last_pass_ms_ = times.pass_ms;
  last_total_ms_ = times.total_ms;
  completed_.push_back(times);
  return true;
}

void GpuTimer::beginFrame() {
  if (!available_ || !active_) return;
  // Oldest first, so that the newest complete frame's figures are the ones left.
  for (std::size_t k = 1; k <= kFrames; ++k) collect(frames_[(current_ + k) % kFrames], false);
  current_ = (current_ + 1) % kFrames;
  // The ring has come round to a frame still in flight: wait for it (only a GPU three frames
  // behind gets here).
  collect(frames_[current_], true);
  frames_[current_].begun = std::chrono::steady_clock::now();
}

void GpuTimer::finish() {
  if (!available_ || open_) return;
  for (std::size_t k = 1; k <= kFrames; ++k) collect(frames_[(current_ + k) % kFrames], true);
}

std::vector<GpuFrameTimes> GpuTimer::takeCompleted() {
  std::vector<GpuFrameTimes> out;
  out.swap(completed_);
  return out;
}

void GpuTimer::begin(GpuPass pass) {
  if (!available_ || !active_ || open_) return;
  Frame& f = frames_[current_];
  const auto p = static_cast<std::size_t>(pass);
  if (f.used[p]) return;  // One query a pass a frame: a pass run twice keeps its first.
  glBeginQuery(GL_TIME_ELAPSED, f.queries[p]);
  f.used[p] = true;
  f.pending = true;
  open_ = true;
}

void GpuTimer::end() {
  if (!available_ || !open_) return;
  glEndQuery(GL_TIME_ELAPSED);
  open_ = false;
}

}  // namespace redline
