#pragma once
// The app's clock on the sim's race tick (sim/tick_phase_timer.h), for `redline bench --race`:
// the CPU time this thread spends in each phase. CPU time rather than wall time, because the
// machines these figures come from are shared and a descheduled thread spends no CPU time.

#include <array>
#include <cstddef>

#include "sim/tick_phase_timer.h"

namespace redline {

/// This thread's CPU time (s), CLOCK_THREAD_CPUTIME_ID.
double threadCpuSeconds();

class CpuPhaseTimer final : public TickPhaseTimer {
 public:
  /// `split`: read the clock at every phase change, for the split. Otherwise only at the first
  /// tick and after the last, so that the total carries no clock reads of its own.
  explicit CpuPhaseTimer(bool split) : split_(split) {}

  void enter(TickPhase phase) override;

  /// CPU time in `phase` from the first tick on (s); zero where not split.
  [[nodiscard]] double seconds(TickPhase phase) const { return seconds_[index(phase)]; }
  /// CPU time from the first tick to the end of the last (s).
  [[nodiscard]] double ticksSeconds() const { return end_s_ - start_s_; }

 private:
  static constexpr std::size_t index(TickPhase p) { return static_cast<std::size_t>(p); }

  bool split_;
  bool started_ = false;
  TickPhase current_ = TickPhase::Setup;
  double since_s_ = 0;
  double start_s_ = 0;
  double end_s_ = 0;
  std::array<double, static_cast<std::size_t>(TickPhase::Done) + 1> seconds_{};
};

}  // namespace redline
