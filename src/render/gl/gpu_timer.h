#pragma once
// GPU time per render pass from timer queries (GL_TIME_ELAPSED; ARB_timer_query, core since GL
// 3.3). One query a pass a frame, in a ring of frames, so that a result is read only once the
// GPU has it (GL_QUERY_RESULT_AVAILABLE) and the CPU never waits for the GPU to finish a frame:
// the figures are those of a frame or two ago. Queries cannot nest, so the passes are timed one
// after another, never one inside another.
//
// A result is kept only if it is possible: a pass's GPU work starts after the CPU issued it (after
// beginFrame) and has ended before its result is read, so no pass can take longer than the CPU's
// clock shows from the frame's beginFrame to the reading. (Their sum can: on a tiled rasteriser
// such as llvmpipe the passes overlap in time, each thread running its tiles' commands in order
// beside the others. 171 ms of frame held 216 ms of passes here on medium.) Mesa's llvmpipe
// (22.3) breaks that: a GL_TIME_ELAPSED query whose begin no rasteriser thread recorded (a pass
// spanning the low preset's mid-frame flushes, or one the driver saw no binned work for) reads as
// the end's clock minus an unset start, ~0 - 1: the machine's uptime in nanoseconds (the
// 41397554 ms median that `render --frames 3` reported). Such a frame is counted as rejected and
// gives no figure.

#include <epoxy/gl.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <optional>
#include <vector>

namespace redline {

enum class GpuPass { Shadow, Opaque, Sky, Transparent, Post, Effects, Upscale, Count };
inline constexpr std::size_t kGpuPasses = static_cast<std::size_t>(GpuPass::Count);

/// "shadow", "opaque", "sky", "transparent", "post", "effects", "upscale".
const char* gpuPassName(GpuPass pass);

/// One frame's GPU times (ms): in all, and per pass (negative: not drawn that frame).
struct GpuFrameTimes {
  double total_ms = 0;
  std::array<double, kGpuPasses> pass_ms{};
};

/// Whether `times`, read `cpu_span_ms` after its frame began on the CPU, can be true: a total
/// that is a number, and no pass longer than that span (see the file's comment).
bool plausibleGpuFrame(const GpuFrameTimes& times, double cpu_span_ms);

class GpuTimer {
 public:
  GpuTimer();  ///< Needs a current context; does nothing where it lacks timer queries.
  ~GpuTimer();
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;

  /// Off (the default), the timer makes no queries: only `redline render` reads them.
  void setActive(bool on) { active_ = on; }
  /// Starts a frame: reads the results of earlier frames that have arrived.
  void beginFrame();
  void begin(GpuPass pass);
  void end();
  /// Waits for every frame still in flight and reads it (the end of a measured run: without it
  /// a run of three frames reads only two, and the last frame's figures are lost).
  void finish();

  /// The newest complete frame's time per pass (negative: not drawn) and in all (ms); nullopt
  /// until one has arrived.
  [[nodiscard]] std::optional<double> lastFrameMs() const { return last_total_ms_; }
  [[nodiscard]] const std::array<double, kGpuPasses>& lastPassMs() const { return last_pass_ms_; }
  /// Every plausible frame read since the last call, oldest first, each once.
  std::vector<GpuFrameTimes> takeCompleted();
  /// Frames whose results were read and were impossible (plausibleGpuFrame), since construction.
  [[nodiscard]] int rejectedFrames() const { return rejected_; }

 private:
  static constexpr std::size_t kFrames = 3;
  struct Frame {
    std::array<GLuint, kGpuPasses> queries{};
    std::array<bool, kGpuPasses> used{};
    bool pending = false;
    std::chrono::steady_clock::time_point begun{};
  };
  /// Reads frame `f` if all its results are in (or `wait`); true when read.
  bool collect(Frame& f, bool wait);

  bool available_ = false;
  bool active_ = false;
  std::array<Frame, kFrames> frames_{};
  std::size_t current_ = 0;
  bool open_ = false;
  std::optional<double> last_total_ms_;
  std::array<double, kGpuPasses> last_pass_ms_{};
  std::vector<GpuFrameTimes> completed_;
  int rejected_ = 0;
};

}  // namespace redline
