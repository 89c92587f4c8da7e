#include "app/net/net_window_ticks.h"

#include <algorithm>

namespace redline::net {

std::optional<std::uint32_t> TickClock::next(double now_s) {
  const double due = (now_s - start_s_) / tick_s_;  // Ticks due by now, fractional.
  if (due - static_cast<double>(tick_) > max_behind_ticks_) {
    const auto resume = static_cast<std::uint32_t>(due - max_behind_ticks_);
    skipped_ += resume - tick_;
    tick_ = resume;
  }
  if (static_cast<double>(tick_ + 1) > due) return std::nullopt;
  return ++tick_;
}

double TickClock::alpha(double now_s) const {
  return std::clamp((now_s - dueS(tick_)) / tick_s_, 0.0, 1.0);
}

}  // namespace redline::net
