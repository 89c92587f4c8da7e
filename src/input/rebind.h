#pragma once
// "Press the control to bind": after start(), the first key or button pressed, or the first
// axis moved clearly away from where it rested when the capture began, becomes the binding,
// with the direction it moved. Axes are compared with their resting value rather than 0, as
// pedals and triggers rest at one end; movement below `axis_threshold` is noise and ignored.
// An axis that rests at an end and moves towards the other binds its whole travel (a "pedal:"
// binding), so a raw pedal reading −1..1 gives 0..1, not only its upper half.
// Without any of that within `timeout_s` the capture gives up. Fed events, not a device, so
// it is tested without SDL.

#include <map>
#include <optional>
#include <string>

#include "input/binding.h"

namespace redline {

struct RebindSettings {
  double axis_threshold = 0.5;  ///< Travel from rest (fraction of -1..1 full scale) that counts.
  double timeout_s = 5.0;
};

class RebindCapture {
 public:
  enum class State { Idle, Listening, Bound, TimedOut, Cancelled };

  explicit RebindCapture(RebindSettings settings = {}) : settings_(settings) {}

  void start(Control control);
  void cancel();
  /// Time passes (s); times out when listening too long.
  void tick(double dt_s);
  void keyPressed(const std::string& key_name);
  void buttonPressed(const std::string& device, const std::string& button);
  /// An axis reading (-1..1). The first reading of an axis while listening is its rest value.
  void axisMoved(const std::string& device, const std::string& axis, double value);

  [[nodiscard]] State state() const { return state_; }
  [[nodiscard]] Control control() const { return control_; }
  /// The captured binding, once state() is Bound.
  [[nodiscard]] const std::optional<Binding>& result() const { return result_; }

 private:
  void bind(Binding b);
  RebindSettings settings_;
  State state_ = State::Idle;
  Control control_ = Control::SteerLeft;
  double waited_s_ = 0;
  std::map<std::string, double> rest_;  ///< "device/axis" -> its value when first seen.
  std::optional<Binding> result_;
};

}  // namespace redline
