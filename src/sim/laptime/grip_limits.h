#pragma once
// What the tires allow at one point of the path at one speed: the cornering speed, the friction
// ellipse's share left for the long way, and the driven axle's and the brakes' force limits with
// the load that shifts between the axles under acceleration.
//
// On a road banked φ (left edge up) with horizontal curvature κ and vertical curvature κ_v, per
// unit mass the tires must give, in the road's plane and along its normal,
//   lateral  f_y = v²·κ·cos φ + g_v·sin φ          g_v = g + v²·κ_v (a dip presses down)
//   normal   n   = g_v·cos φ − v²·κ·sin φ,  plus downforce ½ρ·ClA·v²/m
// and grip is |f_y| ≤ μ·(n + ½ρ·ClA·v²/m). Both sides are linear in u = v², so the cornering
// speed is closed form: (a₁ ∓ μ·b₁)·u ≤ μ·b₀ ∓ a₀ with f_y = a₁·u + a₀, n + aero = b₁·u + b₀.
// Flat, with no downforce: v = √(μ·g/|κ|). The grade's cos (≥ 0.995 on a 10 % slope) is left out.

#include "sim/laptime/laptime_car.h"

namespace redline {

/// The road at one point of the path.
struct PathPoint {
  double curvature = 0;           ///< Horizontal, signed, positive left (1/m).
  double banking_rad = 0;         ///< Cross slope, positive with the left edge up (rad).
  double vertical_curvature = 0;  ///< d²z/ds² (1/m), positive in a dip.
};

/// The fastest speed the tires hold through `p` with no longitudinal force (m/s); +∞ where grip
/// never runs out (a straight, or downforce that outgrows the cornering force).
double corneringSpeedMps(const LapTimeCar& car, const PathPoint& p);

/// The friction ellipse at speed `v`: the share of the tires' longitudinal limit left by the
/// cornering, √(1 − (f_y / f_y,max)²), in [0, 1].
double ellipseShare(const LapTimeCar& car, const PathPoint& p, double speed_mps);

/// The most the driven axles push before either slips, with μ and the loads at `v` (N). The
/// drive splits front_drive_share : rest; pushing moves F·h/L of load from front to rear:
///   front  d·F ≤ μ·(A_f − F·h/L)      rear  (1 − d)·F ≤ μ·(A_r + F·h/L)
/// with A_f, A_r the axle loads at constant speed (weight share and downforce share).
double tractionLimitN(const LapTimeCar& car, const PathPoint& p, double speed_mps);

/// The most the tires slow the car by before an axle locks (N), braking moving F·h/L forward
/// and the brakes' torque split front_brake_bias : rest:
///   front  b·F ≤ μ·(A_f + F·h/L)      rear  (1 − b)·F ≤ μ·(A_r − F·h/L)
double brakeGripLimitN(const LapTimeCar& car, const PathPoint& p, double speed_mps);

/// The same, never more than the brakes' torque at the road, F ≤ T_max / r (N).
double brakeLimitN(const LapTimeCar& car, const PathPoint& p, double speed_mps);

}  // namespace redline
