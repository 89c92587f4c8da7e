#include "sim/ai/line_offset.h"

#include <algorithm>

namespace redline {

void LineOffset::joinFrom(double my_lateral_m, double line_offset_m) {
  if (joined_) return;
  join_m_ = my_lateral_m - line_offset_m;
  joined_ = true;
}

void LineOffset::update(double wanted_shift_m, double lo_m, double hi_m, double line_offset_m, double my_lateral_m,
                        double dt_s, const AiDriverSettings& settings) {
  const double step = settings.shift_rate_mps * dt_s;
  shift_m_ += std::clamp(wanted_shift_m - shift_m_, -step, step);
  const double join_step = settings.join_rate_mps * dt_s;
  join_m_ -= std::clamp(join_m_, -join_step, join_step);
  // Keep the line I follow out of the road beside the cars alongside: the shift takes up what
  // the line, the pass or the join would move into it. Squeezed, hold where I am.
  const double line_here = line_offset_m + join_m_;  // After this tick's join.
  const double wanted = line_here + shift_m_;
  const double allowed = lo_m > hi_m ? my_lateral_m : std::clamp(wanted, lo_m, hi_m);
  if (allowed != wanted) shift_m_ = allowed - line_here;
}

}  // namespace redline
