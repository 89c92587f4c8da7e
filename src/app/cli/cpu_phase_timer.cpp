#include "app/cli/cpu_phase_timer.h"

#include <ctime>

namespace redline {

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void CpuPhaseTimer::enter(TickPhase phase) {
  if (phase == current_) return;
  const bool ticking = phase != TickPhase::Setup && phase != TickPhase::Done;
  if (!split_ && started_ && ticking) {
    current_ = phase;  // Within the ticks: nothing to read.
    return;
  }
  const double now = threadCpuSeconds();
  if (!started_ && ticking) {
    started_ = true;
    start_s_ = now;
  } else if (started_ && split_) {
    seconds_[index(current_)] += now - since_s_;
  }
  if (phase == TickPhase::Done) end_s_ = now;
  since_s_ = now;
  current_ = phase;
}

}  // namespace redline
