#include "sim/ai/wide_lift.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "sim/ai/banked_grip.h"

namespace redline {

double wideLiftShare(const RacingLine& r, const AiDriverSettings& s, const VehicleState& state, const LinePosition& at,
                     double speed_mps, double line_now_m, double shift_m) {
  const double kappa_here = r.curvature[at.here];
  // Not slow: under the speed where the road's grip could be spent by a bend (v² = a·R at 1 g
  // round its 10 m hairpins, 10 m/s) it is not sliding but off its line (after a spin or reset),
  // and joins it under power.
  if (speed_mps <= 10 || std::abs(kappa_here) <= s.wide_lift_min_curvature_per_m) return 0;
  // And only cornering near the grip the plan corners with: a car off its line on purpose
  // (yielding, passing, joining) and not sliding is not running wide. (The cornering alone: the
  // friction circle's √(a_x² + a_y²) instead was tried, since a car accelerating out of
  // aalborg's hairpin at 0.42 g with 0.84 g of cornering kept 0.74 throttle and ran 3.3 m wide;
  // alone, 3 laps of every circuit had 568 wall hits against 605, but a 12-car race on Greeble
  // City 10 wall hits and 8 contacts against 4 and 0: docs/design.md.)
  // On a banked road, the tires' share of it and their limit there (banked_grip.h).
  const double banking = at.here < r.banking_rad.size() ? r.banking_rad[at.here] : 0.0;
  const BankedGrip grip = bankedGrip(state.lateral_accel_g * units::kGravity, banking, r.limits.lateralAccel(speed_mps));
  if (std::abs(grip.lateral_mps2) < s.wide_lift_grip_share * grip.limit_mps2) {
    return 0;
  }
  const double wide_m = (kappa_here > 0 ? -1.0 : 1.0) * (at.lateral_m - line_now_m - shift_m);
  return std::clamp((wide_m - s.wide_lift_from_m) / s.wide_lift_span_m, 0.0, 1.0);
}

}  // namespace redline
