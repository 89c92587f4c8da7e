#include "sim/tire/tire_slip.h"

#include <algorithm>
#include <cmath>

#include "core/hypot_bound.h"

namespace redline {

// Past full lock (κ = −1) or beyond a few hundred percent of spin the force curve is flat, so the
// slips are bounded to keep a long standstill wheelspin from winding them up without end.
constexpr double kMaxSlip = 5.0;

void TireSlip::update(double wheel_surface_speed_mps, double vx_mps, double vy_mps,
                      double longitudinal_relaxation_m, double lateral_relaxation_m, double dt_s) {
  const double speed = std::fabs(vx_mps);
  const double hx = dt_s / longitudinal_relaxation_m;
  const double hy = dt_s / lateral_relaxation_m;
  kappa_ = (kappa_ + hx * (wheel_surface_speed_mps - vx_mps)) / (1.0 + hx * speed);
  tan_alpha_ = (tan_alpha_ - hy * vy_mps) / (1.0 + hy * speed);
  kappa_ = std::clamp(kappa_, -kMaxSlip, kMaxSlip);
  tan_alpha_ = std::clamp(tan_alpha_, -kMaxSlip, kMaxSlip);
}

}  // namespace redline

namespace redline {

void TireSlip::limitTo(double cx, double cy, double limit) {
  // Nearly always well inside the limit: the sum of squares says so for a fraction of hypot's
  // cost, with a margin far beyond its rounding, so the result is hypot's bit for bit.
  if (withinBound(cx * kappa_, cy * tan_alpha_, limit)) return;
  const double magnitude = std::hypot(cx * kappa_, cy * tan_alpha_);
  if (magnitude > limit && magnitude > 0) {
    const double scale = limit / magnitude;
    kappa_ *= scale;
    tan_alpha_ *= scale;
  }
}

}  // namespace redline
