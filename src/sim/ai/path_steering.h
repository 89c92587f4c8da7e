#pragma once
// Steering onto the line (positive right; curvature and offsets positive left): a Stanley
// controller with curvature feed-forward, on the line a short preview ahead of the car,
//   δ = L·κ + K_us·v²·κ/g  +  ψ_e  +  atan(k·e / (v + v₀))  +  k_r·(r_line − r)  +  k_i·∫e dt
// — the kinematic angle for the line's curvature, the understeer the car needs on top of it at
// speed, the heading error, the cross-track error, damping on the yaw rate against the line's
// (r_line = v·κ; without it the loop weaves at 250 km/h), and a little integral action that takes
// up whatever understeer K_us does not. The lock is bounded by what the tires can use at the
// speed, δ ≤ L·μg/v² plus the understeer and an allowance, so that a car far off its line (a
// rolling start from the wrong side) turns back gently.

#include "sim/ai/ai_driver_settings.h"
#include "sim/ai/line_position.h"
#include "sim/ai/racing_line.h"
#include "sim/track/centerline.h"
#include "sim/vehicle/car_settings.h"
#include "sim/vehicle/vehicle_state.h"

namespace redline {

class PathSteering {
 public:
  /// The wheel (−1..1) that takes the car onto its line shifted `shift_m` and `join_m` to the
  /// left (the two added in that order).
  float steer(const Centerline& c, const RacingLine& r, const CarSettings& car, const AiDriverSettings& s,
              const VehicleState& state, const LinePosition& at, double speed_mps, double shift_m, double join_m,
              double dt_s);

  void reset() { integral_ = 0; }

 private:
  double integral_ = 0;  // ∫ cross-track error (m·s).
};

}  // namespace redline
