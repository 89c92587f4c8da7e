#pragma once
// The smoothing pass (renderer.cpp's kFxaaFragment) on the CPU, for a software rasteriser.
//
// On Mesa's llvmpipe the pass was a third of the frame's CPU time: each of its five taps is a
// gather of eight texels through the sampler's generic code, run once per pixel. Here the same
// sums run over the image read back into memory: each pixel's luma once (the shader took five),
// the taps as plain loads along the rows, and a block of eight pixels whose luma range is under
// the edge threshold (most of the frame) copied as it is. Flags say which spans of each row it
// changed, so that the renderer copies only those back to the screen. The output is the shader's
// to within float rounding (3 pixels of 921,600 in a test frame, by up to 3 levels of 255).
//
// A GPU does the pass faster than the read-back and upload alone; renderer.cpp uses this only
// where GL_RENDERER names a software rasteriser.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

namespace redline {

/// Columns [x0, x1) are smoothed in rows [0, top); above top they are sky.
struct SmoothingBand {
  int x0 = 0, x1 = 0, top = 0;
};

/// An image as glReadPixels gives it: RGBA8 pixels (in memory R, G, B, A; read as a
/// little-endian uint32, R in the low byte), row 0 at the bottom.
struct ImageView {
  const std::uint32_t* pixels = nullptr;
  int width = 0, height = 0;
};

class SmoothingFilter {
 public:
  enum class Kernel { Best, Scalar };  ///< Best: AVX2 where the CPU has it. Scalar: for tests.

  /// Shares each image's rows, in chunks, among `threads` threads: this one and threads − 1 of its own.
  /// Make it before pinning the calling thread to a CPU: its threads inherit the caller's CPUs.
  explicit SmoothingFilter(int threads, Kernel kernel = Kernel::Best);
  ~SmoothingFilter();
  SmoothingFilter(const SmoothingFilter&) = delete;
  SmoothingFilter& operator=(const SmoothingFilter&) = delete;

  /// Columns per flag of run()'s `changed`.
  static constexpr int kChangedSpanPx = 16;
  /// Flags a row of `width` pixels has in run()'s `changed`.
  static constexpr int changedSpans(int width) { return (width + kChangedSpanPx - 1) / kChangedSpanPx; }
  /// The rows run() writes, [0, top): below the highest top of the bands with any columns in an
  /// image `width`×`height`. It reads one row more (the taps above the last), where there is one.
  static int rowsWritten(std::span<const SmoothingBand> bands, int width, int height);

  /// Makes rows [from, n) of run()'s input readable and returns n (> from); called on run()'s
  /// thread, in order, until every row the filter reads is in. (A return not past `from` is
  /// taken as the rest being there already.)
  using RowSource = std::function<int(int from)>;

  /// Writes the rows of `out` (in.width × in.height) below the highest band's top: the smoothed
  /// image within the bands, `sky` elsewhere; the rows above are left as they were. Rows of
  /// `in` above the highest top + 1 are not read. With `changed` (changedSpans(width) flags a
  /// row, row 0 first), each span of kChangedSpanPx columns of those rows is flagged 1 where a
  /// pixel of `out` differs from `in`'s, 0 where none does. With `source`, the input's rows
  /// arrive while the filter runs: the other threads smooth the rows in while this one reads more.
  void run(ImageView in, std::span<std::uint32_t> out, std::span<const SmoothingBand> bands, std::uint32_t sky,
           std::span<std::uint8_t> changed = {}, const RowSource& source = {});

  /// Runs task(part, thread) for every part in [0, parts), shared among this thread (thread 0)
  /// and the filter's own (1 .. threads() − 1), each taking the next part when it is free; returns
  /// when all are done. For other per-frame work on the frame in memory (the CPU upscale): the
  /// filter's threads are idle between run()s, and starting threads each frame costs more.
  /// `thread` indexes per-thread scratch. Not while run() or another shareParts() is in progress.
  using PartTask = std::function<void(int part, int thread)>;
  void shareParts(int parts, const PartTask& task);

  [[nodiscard]] int threads() const { return static_cast<int>(workers_.size()) + 1; }
  /// Whether the AVX2 kernel runs (false for Kernel::Scalar or where the CPU lacks it).
  [[nodiscard]] bool vectorised() const { return vectorised_; }

 private:
  struct Job {
    ImageView in;
    std::uint32_t* out = nullptr;
    std::span<const SmoothingBand> bands;
    std::uint32_t sky = 0;
    std::uint8_t* changed = nullptr;  ///< Null: no flags asked for.
    int top = 0;                      ///< rowsWritten().
    const PartTask* task = nullptr;   ///< Set: a shareParts() job of `parts` parts, not a smoothing.
    int parts = 0;
  };
  static constexpr int kChunkRows = 16;  ///< Rows a thread takes at a time.
  void rows(const Job& job, int y0, int y1, std::vector<float>& luma) const;
  /// A thread's part of a run: chunks of rows until none is left. `index`: its luma ring.
  void share(const Job& job, std::size_t index);
  void work(std::size_t index);
  /// A thread's part of a shareParts() job: parts until none is left.
  void takeParts(const Job& job, std::size_t index);
  /// One thread's part of either kind of job (thread `index`: 0 the caller's).
  void doPart(const Job& job, std::size_t index);
  /// Hands `job` to the workers, `readable` of its input rows in so far, and wakes them.
  void begin(const Job& job, int readable);
  /// The caller's part of the job begun, then the wait for the workers' parts.
  void finish();

  bool vectorised_ = false;
  std::vector<std::thread> workers_;
  std::vector<std::vector<float>> luma_;  ///< Per thread: three rows of luma, a ring.
  std::mutex mutex_;
  std::condition_variable start_, done_, readable_changed_;
  Job job_;
  std::atomic<int> next_chunk_{0};  ///< The next chunk of rows to be taken.
  int readable_ = 0;                ///< Input rows readable so far (guarded by mutex_).
  std::uint64_t generation_ = 0;  ///< Counts run() calls: a worker starts on a new value.
  int pending_ = 0;               ///< Workers yet to finish this generation.
  bool stop_ = false;
};

}  // namespace redline
