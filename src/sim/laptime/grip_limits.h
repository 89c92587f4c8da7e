#pragma once
// What the tires allow at one point of the path at one speed: the cornering speed, the friction
// ellipse's share left for the long way, and the driven axle's and the brakes' force limits, with
// the load that shifts between the axles and between the wheels of each axle.
//
// On a road banked φ (left edge up) with horizontal curvature κ and vertical curvature κ_v, per
// unit mass the tires must give, in the road's plane and along its normal,
//   lateral  f_y = v²·κ·cos φ + g_v·sin φ          g_v = g + v²·κ_v (a dip presses down)
//   normal   n   = g_v·cos φ − v²·κ·sin φ,  plus downforce ½ρ·ClA·v²/m
// Both are linear in u = v². The grade's cos (≥ 0.995 on a 10 % slope) is left out.
//
// The tires are the car's (sim/tire): a wheel at load Fz gives at most peakMu(tire, Fz)·Fz, and
// the sim model's brush tire gives less per newton the more it carries (μ falls 15 % of itself
// when the R8's load doubles). So where the load goes matters:
//   - between the axles: the static weight split w_f : 1 − w_f, the downforce split, and a
//     longitudinal force F moving F·h/L from the front to the rear (or back, braking);
//   - across each axle in a corner: the roll moment m·|f_y|·h about the road is carried by the
//     two axles in proportion to their roll stiffness, k_f : 1 − k_f (laptime_car.h), so each
//     outer wheel gains and each inner wheel loses ΔF_f = k_f·m·|f_y|·h / t_f at the front and
//     ΔF_r = (1 − k_f)·m·|f_y|·h / t_r at the rear; an inner wheel never carries less than 0
//     (it lifts and the outer takes the axle's whole load).
// In a steady corner each axle must give the share of the cornering force its distance from the
// centre of mass sets (the yaw balance, F_y,f·a = F_y,r·b): the front w_f·m·f_y, the rear
// (1 − w_f)·m·f_y. An axle's most is the sum of its two tires' peaks at their own loads (for a
// tire that slips, the cos α* of it at its peak slip angle that points at the corner's centre),
// so the car corners at the lateral acceleration the weaker axle holds:
//   a_y,max(v) = the largest a with  P_f(a, v) ≥ w_f·m·a  and  P_r(a, v) ≥ (1 − w_f)·m·a
// with P the axle's peak force at the loads that a and v give it. The loads depend on a itself,
// so a_y,max is solved by bisection on a (each side's P − share·m·a falls as a grows), and the
// cornering speed by bisection on v of |f_y(v)| ≤ a_y,max(v).
// With a tire of constant μ, no downforce and no banking this is the point mass's
// v = √(μ·g/|κ|) (the transfers cost a constant-μ tire nothing, even once a wheel lifts). The
// R8 on `test skidpad`'s 45.72 m circle, with the drive and the differential (lateralLimitMps2):
// 0.948 g, 0.87 of its static μ (1.092); the sim's car holds 0.941 g there
// (laptime_car_test.cpp says what the rest is).

#include "sim/laptime/laptime_car.h"

namespace redline {

/// The road at one point of the path.
struct PathPoint {
  double curvature = 0;           ///< Horizontal, signed, positive left (1/m).
  double banking_rad = 0;         ///< Cross slope, positive with the left edge up (rad).
  double vertical_curvature = 0;  ///< d²z/ds² (1/m), positive in a dip.
};

/// Each wheel's load in a corner (N): the outer and inner wheel of each axle.
struct WheelLoads {
  double front_outer_N = 0, front_inner_N = 0, rear_outer_N = 0, rear_inner_N = 0;
};

/// The loads at speed `v` with lateral acceleration `lateral_mps2` (magnitude, in the road's
/// plane) and longitudinal force `longitudinal_N` at the tires (positive driving forward).
WheelLoads wheelLoads(const LapTimeCar& car, const PathPoint& p, double speed_mps, double lateral_mps2,
                      double longitudinal_N = 0);

/// The most lateral acceleration both axles hold at speed `v` holding that speed (m/s², per
/// unit mass in the road's plane): a_y,max above, with the drive that holds the speed against
/// drag, rolling and slip drag taking load off the front, using the driven wheels' friction and,
/// through a limited-slip differential, pushing the inner wheel harder than the outer (a yaw
/// moment the front must answer: grip_limits.cpp says how much); never more than the car's
/// lateral_accel_cap_mps2 (the classic model's friction step).
double lateralLimitMps2(const LapTimeCar& car, const PathPoint& p, double speed_mps);

/// What the tires' cornering costs along the path at speed `v` (N): a brush tire gives its side
/// force F by slipping at an angle α (brush_tire.h), so the force leans back against the motion
/// by F·sin α and the drive must make that up as it does drag (at the R8's limit on the skidpad,
/// about 1.7 kN of the 2 kN its wheels push with). Each axle gives its share of the cornering
/// force (the yaw balance) at the same fraction u of its peak on both wheels; a wheel at u of
/// its peak μ·Fz runs at
///   r = 1 − ∛(1 − u),   tan α = r · 3μFz / Cα(Fz)
/// (the brush force μFz·(1 − (1 − r)³) with r = φ/(3μFz), φ = Cα·tan α), so the drag is
/// Σ u·μᵢFzᵢ·sin αᵢ. 0 where the car's tires do not slip (tires_slip false) or on a straight.
double slipDragN(const LapTimeCar& car, const PathPoint& p, double speed_mps);

/// The fastest speed the tires hold through `p` with no longitudinal force (m/s); +∞ where grip
/// never runs out (a straight, or downforce that outgrows the cornering force).
double corneringSpeedMps(const LapTimeCar& car, const PathPoint& p);

/// The friction ellipse at speed `v`: the share of the tires' longitudinal limit left by the
/// cornering, √(1 − (f_y / a_y,max)²), in [0, 1].
double ellipseShare(const LapTimeCar& car, const PathPoint& p, double speed_mps);

/// The most the driven axles push before either slips, with the loads at `v` (N). The drive
/// splits front_drive_share : rest; pushing moves F·h/L of load from front to rear:
///   front  d·F ≤ P_f(A_f − F·h/L)      rear  (1 − d)·F ≤ P_r(A_r + F·h/L)
/// with A_f, A_r the axle loads at constant speed (weight share and downforce share) and P an
/// axle's two tires' peak force at that load, shared evenly. With a constant μ, P(A) = μ·A and
/// the bounds are F ≤ μ·A_f / (d + μ·h/L) and μ·A_r / ((1 − d) − μ·h/L); with the tires' load
/// sensitivity they are solved by bisection on F.
double tractionLimitN(const LapTimeCar& car, const PathPoint& p, double speed_mps);

/// The most the tires slow the car by before an axle locks (N), braking moving F·h/L forward
/// and the brakes' torque split front_brake_bias : rest:
///   front  b·F ≤ P_f(A_f + F·h/L)      rear  (1 − b)·F ≤ P_r(A_r − F·h/L)
double brakeGripLimitN(const LapTimeCar& car, const PathPoint& p, double speed_mps);

/// The same, never more than the brakes' torque at the road, F ≤ T_max / r (N).
double brakeLimitN(const LapTimeCar& car, const PathPoint& p, double speed_mps);

}  // namespace redline
