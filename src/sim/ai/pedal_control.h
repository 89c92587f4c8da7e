#pragma once
// Throttle and brake from the speed error e = target − v (m/s):
//   e ≥ 0             throttle = cruise + gain·e          (full 1 m/s under the target)
//   −band < e < 0     throttle = cruise + lift_gain·e     (a lift for a small overspeed)
//   e ≤ −band         brake = brake_gain·(−e − band)      (full 5 m/s beyond the band)
// The band keeps the AI from stabbing the brakes for every small overspeed.
// The throttle is held inside the friction circle: with the tires already giving a_y of the a_lat
// they have, the drive may ask only the share √(1 − (a_y/a_lat)²) of theirs, so the throttle is at
// most cruise + (1 − cruise)·that share (the cruise throttle about holds the speed, asking no
// force of the tires beyond the drag). Flooring it out of a bend below the planned speed (the plan
// is a ceiling the car may be under) otherwise spins the rear tires wide into the wall.
// Braking is fed forward from the plan: where the profile decelerates, the pedal is what gives
// that deceleration, (a_plan − a_drag) / a_full, plus brake_gain per m/s still over the target.
// The speed error alone (a P controller with a dead band) lags the plan by some m/s through every
// braking zone: the car arrived at Greeble City's hairpins 3-5 km/h over its plan, at 1.02 g
// where it planned 0.97, and ran 1.3 m wide. And never more pedal than the tires' peak grip can
// use: past it ABS cycles the wheels, and full pedal from 230 km/h on Proving Ground took off only
// 0.24 g.

#include "sim/ai/ai_driver_settings.h"
#include "sim/driver_input.h"

namespace redline {

/// What the pedals work from, each tick.
struct PedalDemand {
  double error_mps = 0;         ///< Target speed less the car's (m/s).
  double drive_share = 1;       ///< Share of the tires' longitudinal grip the cornering leaves (0..1).
  double planned_decel_mps2 = 0;  ///< The plan's braking where the car is braking for (m/s²).
  double drag_decel_mps2 = 0;   ///< What drag alone takes off (m/s²).
  double full_brake_mps2 = 10;  ///< What full pedal takes off (m/s²).
  double grip_decel_mps2 = 10;  ///< What the tires' peak grip can take off (m/s²).
};

/// Sets `in`'s throttle and brake; leaves the rest of `in` alone.
void setPedals(const PedalDemand& d, const AiDriverSettings& s, DriverInput& in);

/// √(1 − (a_y/a_lat)²), 0 at or past the limit (-).
double driveShare(double lateral_accel_mps2, double lateral_limit_mps2);

}  // namespace redline
