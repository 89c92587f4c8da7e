#pragma once
// Pedals report raw counts over a range that differs per device, and some rest at the top of
// it (SDL reports many pedals as -32768 pressed .. 32767 released). The calibration learns the
// range from what the pedal reports: the lowest and highest raw value seen. Until the pedal has
// moved over at least `min_span` counts it reads 0, so an untouched pedal never brakes.

namespace redline {

class PedalCalibration {
 public:
  /// `released_is_high`: the raw value falls as the pedal is pressed.
  explicit PedalCalibration(bool released_is_high = false, double min_span = 1000.0)
      : released_is_high_(released_is_high), min_span_(min_span) {}

  /// Feeds one raw reading; returns the travel 0 (released) .. 1 (floored).
  double update(double raw);
  /// Travel for a raw value with the range learnt so far, without learning from it.
  [[nodiscard]] double travel(double raw) const;
  [[nodiscard]] bool calibrated() const { return seen_ && max_ - min_ >= min_span_; }
  [[nodiscard]] double minRaw() const { return min_; }
  [[nodiscard]] double maxRaw() const { return max_; }
  /// Restores a range saved in the settings.
  void setRange(double min_raw, double max_raw);

 private:
  bool released_is_high_;
  double min_span_;
  bool seen_ = false;
  double min_ = 0, max_ = 0;
};

}  // namespace redline
