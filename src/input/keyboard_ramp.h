#pragma once
// Keys are on or off; a steering value that jumps from 0 to full lock in one frame would spin
// the car. A key therefore moves its control towards the target at a rate (units/s), and back
// to rest faster when released, as a driver's hands would: the report's "digital controls feel
// analog" smoothing.

namespace redline {

struct KeyboardRampSettings {
  double steer_rate_per_s = 2.5;       ///< Towards full lock while a steer key is held (1/s).
  double steer_return_per_s = 5.0;     ///< Back towards centre when released or reversed (1/s).
  double pedal_rate_per_s = 5.0;       ///< Throttle and brake rise (1/s).
  double pedal_release_per_s = 10.0;   ///< Throttle and brake fall (1/s).
};

/// One key-driven control. Steering: target -1, 0 or +1; pedals: 0 or 1.
class KeyboardRamp {
 public:
  KeyboardRamp(double rise_per_s, double fall_per_s) : rise_(rise_per_s), fall_(fall_per_s) {}
  /// Moves the value towards `target` over `dt_s` and returns it. Moving away from zero uses
  /// the rise rate; towards zero (or across it) the fall rate until it crosses.
  double update(double target, double dt_s);
  [[nodiscard]] double value() const { return value_; }
  void reset() { value_ = 0; }

 private:
  double rise_, fall_;
  double value_ = 0;
};

/// The keyboard's steer, throttle and brake ramps together.
struct KeyboardControls {
  explicit KeyboardControls(const KeyboardRampSettings& s = {})
      : steer(s.steer_rate_per_s, s.steer_return_per_s),
        throttle(s.pedal_rate_per_s, s.pedal_release_per_s),
        brake(s.pedal_rate_per_s, s.pedal_release_per_s) {}
  KeyboardRamp steer, throttle, brake;
};

}  // namespace redline
