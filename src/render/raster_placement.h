#pragma once
// Which CPU each of a software rasteriser's threads runs on, beside the thread issuing GL calls.
//
// Mesa's llvmpipe shades on one thread per core, named "llvmpipe-N", beside the thread that
// issues the GL calls and sets up (transforms and bins) the triangles. On two cores that is three
// threads for two CPUs, and Linux placed them badly. llvmpipe's thread 0 starts each flushed
// batch while the others wait for it at a barrier. It was woken onto the issuing thread's CPU and
// queued there behind it, while the other CPU sat idle: sched_switch traces of `redline render`
// showed no rasteriser thread running through the 1.6 ms of the scene's set-up, though each of
// its eight runs had been flushed, and a CPU idle for 4.6 ms of a 17 ms frame.
//
// The plan here: the issuing thread keeps the first CPU, and thread k the CPU after it. The
// last thread, which has no CPU of its own, is the one that moves. While the issuing thread
// waits for the rasteriser, the last thread takes the issuing thread's CPU. While the issuing
// thread sets up work, the last thread moves beside the others. Only that one thread moves, so
// a switch is one system call. `redline render` at 1280×720 on two cores, three sets of eight
// alternating runs against `--no-thread-placement`: 58.2, 57.0 and 57.1 fps median against 53.3,
// 52.5 and 53.0; p95 19.5 to 19.6 ms against 21.7 to 22.6. A trace put the idle CPU time at 1.8 ms
// a frame.
//
// Linux only (sched_setaffinity). Elsewhere, or where the rasteriser is not llvmpipe, or its
// thread count is not the process's CPU count (LP_NUM_THREADS set), or an affinity call fails,
// nothing is placed and the scheduler decides as before.

#include <sys/types.h>

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace redline {

struct RasterThread {
  int index = 0;  ///< N of "llvmpipe-N".
  pid_t tid = 0;  ///< Linux thread id.
};

/// llvmpipe's rasteriser threads among the threads listed in `task_dir` (a directory laid out as
/// /proc/self/task: one directory per thread id, each with a `comm` file), by index. Other
/// threads, and names other than "llvmpipe-" and digits, are left out.
std::vector<RasterThread> findRasterThreads(const std::string& task_dir);

/// The CPUs the calling thread may run on (sched_getaffinity); empty where that is unknown.
std::vector<int> allowedCpus();

/// Which CPU each thread is held to, in each phase of a frame.
struct PlacementPlan {
  int issuer_cpu = 0;           ///< The thread issuing GL calls, always.
  std::vector<int> while_issuing;  ///< Rasteriser thread k while the issuer sets up work.
  std::vector<int> while_waiting;  ///< Rasteriser thread k while the issuer waits for it.
};

/// The plan for `threads` rasteriser threads on the CPUs `cpus` (those the process may use):
/// none unless there are at least two CPUs and one thread per CPU.
std::optional<PlacementPlan> planPlacement(std::span<const int> cpus, std::size_t threads);

class RasterPlacement {
 public:
  /// For this process's llvmpipe threads, the calling thread being the issuer; null where the
  /// plan does not apply (see the header's comment). `gl_renderer`: GL_RENDERER's string.
  static std::unique_ptr<RasterPlacement> forThisProcess(std::string_view gl_renderer);
  /// Gives every thread back the CPUs it was allowed before.
  ~RasterPlacement();
  RasterPlacement(const RasterPlacement&) = delete;
  RasterPlacement& operator=(const RasterPlacement&) = delete;

  /// The issuing thread is about to set up work while the rasteriser shades what it was given.
  void issuing();
  /// The issuing thread is about to wait for the rasteriser (a draw sampling a texture still
  /// being rendered, glFinish, or a frame's end).
  void waiting();
  /// Every thread back where the scheduler wants it, until the next issuing() or waiting().
  void release();
  /// Whether a plan is in force (after issuing() or waiting(), before release()).
  [[nodiscard]] bool placed() const { return phase_ != Phase::Released; }

 private:
  enum class Phase { Released, Issuing, Waiting };
  RasterPlacement(PlacementPlan plan, std::vector<RasterThread> threads, pid_t issuer, std::vector<int> allowed);
  void enter(Phase phase);
  /// False when the call failed: then everything is released and the plan dropped.
  bool hold(pid_t tid, int cpu);

  PlacementPlan plan_;
  std::vector<RasterThread> threads_;
  pid_t issuer_ = 0;
  std::vector<int> allowed_;  ///< The process's CPUs when made, given back on release.
  Phase phase_ = Phase::Released;
  bool failed_ = false;
};

}  // namespace redline
