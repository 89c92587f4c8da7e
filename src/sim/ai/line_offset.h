#pragma once
// Where across the road the AI drives relative to its racing line: the shift (pulled out to pass,
// or held off a car alongside) and the join (off the grid or after a reset, the car eases onto
// its line from where it is rather than swerve across the road). Both rate-limited.

#include "sim/ai/ai_driver_settings.h"

namespace redline {

class LineOffset {
 public:
  /// The first call after construction or reset() starts the join from where the car is:
  /// `my_lateral_m` across the road where its line is at `line_offset_m` (both left, m).
  void joinFrom(double my_lateral_m, double line_offset_m);

  /// One tick: the shift moves towards `wanted_shift_m` at the settings' shift rate, the join
  /// eases towards zero at its join rate, and then the shift takes up whatever would put the line
  /// followed outside [lo_m, hi_m] (the road the cars beside leave me); squeezed (lo > hi), the
  /// line followed is where the car is, `my_lateral_m`. `line_offset_m`: the racing line here.
  void update(double wanted_shift_m, double lo_m, double hi_m, double line_offset_m, double my_lateral_m,
              double dt_s, const AiDriverSettings& settings);

  void reset() {
    joined_ = false;
    shift_m_ = 0;
  }

  [[nodiscard]] double shiftM() const { return shift_m_; }
  [[nodiscard]] double joinM() const { return join_m_; }

 private:
  double shift_m_ = 0;    // Sideways from the racing line, to pass or make room (m).
  double join_m_ = 0;     // Sideways from the line at the start, easing to zero (m).
  bool joined_ = false;   // Whether joinFrom has set join_m_ to where the car starts.
};

}  // namespace redline
