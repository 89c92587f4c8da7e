#pragma once
// The window client's tick clock: tick k of the race is due k ticks (1/240 s each) after the
// RaceStart arrived, as the headless client counts them (race_client.cpp), read against a
// steady clock the caller passes in (the network thread's, or a test's fake one). A thread
// that was held up runs the ticks it owes one after another, but never more than
// `max_catch_up_s` of them: past that it starts again from now, as the server does
// (race_server.cpp's 0.25 s), and the ticks in between are skipped.

#include <cstdint>
#include <optional>

namespace redline::net {

class TickClock {
 public:
  TickClock(double start_s, double tick_s, double max_catch_up_s)
      : start_s_(start_s), tick_s_(tick_s), max_behind_ticks_(max_catch_up_s / tick_s) {}

  /// The next tick to run at `now_s` (one more than the last, or further on after a skip), or
  /// nullopt when it is not due yet.
  std::optional<std::uint32_t> next(double now_s);
  /// The last tick run (0 before the first).
  [[nodiscard]] std::uint32_t tick() const { return tick_; }
  /// When tick `tick` is due on the caller's clock (s).
  [[nodiscard]] double dueS(std::uint32_t tick) const { return start_s_ + static_cast<double>(tick) * tick_s_; }
  /// When the next tick is due (s).
  [[nodiscard]] double nextDueS() const { return dueS(tick_ + 1); }
  /// How far `now_s` is past the last tick run, in ticks, clamped to 0..1: the drawn car's
  /// interpolation between the last tick but one and the last.
  [[nodiscard]] double alpha(double now_s) const;
  /// Ticks skipped so far (stalls longer than the catch-up).
  [[nodiscard]] std::int64_t skipped() const { return skipped_; }
  [[nodiscard]] double tickS() const { return tick_s_; }

 private:
  double start_s_, tick_s_, max_behind_ticks_;
  std::uint32_t tick_ = 0;
  std::int64_t skipped_ = 0;
};

}  // namespace redline::net
