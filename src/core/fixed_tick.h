#pragma once
// The simulation's clock: an integer tick count at a fixed rate. Time inside the sim is
// ticks × dt, never wall-clock time, so a run is reproducible whatever the machine does.

#include <cstdint>

namespace redline {

class FixedTick {
 public:
  /// `hz` ticks per second; Redline's sim runs at 240 Hz or more (docs/design.md, "Layers and the loop").
  explicit FixedTick(int hz) : hz_(hz), dt_(1.0 / hz) {}

  void advance() { ++count_; }
  [[nodiscard]] std::int64_t count() const { return count_; }
  [[nodiscard]] int hz() const { return hz_; }
  [[nodiscard]] double dt() const { return dt_; }  ///< Tick length (s).
  [[nodiscard]] double seconds() const { return static_cast<double>(count_) * dt_; }
  /// Whole ticks in `seconds` of sim time, rounded to nearest.
  [[nodiscard]] std::int64_t ticksIn(double seconds) const {
    return static_cast<std::int64_t>(seconds * hz_ + 0.5);
  }

 private:
  int hz_;
  double dt_;
  std::int64_t count_ = 0;
};

}  // namespace redline
