#include "input/keyboard_ramp.h"

#include <algorithm>
#include <cmath>

namespace redline {

double KeyboardRamp::update(double target, double dt_s) {
  if (!std::isfinite(target) || !(dt_s > 0)) return value_;
  const double diff = target - value_;
  // Away from rest (same side as the value, or from 0) rises; anything else returns.
  const bool rising = std::abs(target) > std::abs(value_) && (value_ == 0 || (target > 0) == (value_ > 0));
  const double rate = rising ? rise_ : fall_;
  const double step = std::min(std::abs(diff), rate * dt_s);
  double next = value_ + (diff > 0 ? step : -step);
  // Crossing zero on a reversal: stop at zero this tick, rise from there on the next.
  if (!rising && value_ != 0 && (next > 0) != (value_ > 0) && next != 0) next = 0;
  value_ = next;
  return value_;
}

}  // namespace redline
