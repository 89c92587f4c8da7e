#pragma once
// The engine's pull at the driven wheels at a road speed, in whichever gear pulls hardest:
//   rpm = v / r · i_g · i_f · 60/2π,   F = T_full(rpm) · i_g · i_f · η / r
// among the gears whose rpm lies within the rev limits (1st below launch_rpm slips the clutch,
// the engine held at launch_rpm, so a standing start has drive).

#include "sim/laptime/laptime_car.h"

namespace redline {

struct WheelDrive {
  double force_N = 0;  ///< Tractive force at the road (N); 0 where no gear is usable.
  int gear = 0;        ///< 1..N; 0 where none is usable (above every gear's rev limit).
  double rpm = 0;      ///< Engine speed in that gear (rev/min).
  bool clutch_slipping = false;  ///< 1st below launch_rpm: the engine does not follow the wheels.
};

WheelDrive bestGearDrive(const LapTimeCar& car, double speed_mps);

/// What spins up with the car, as mass on the road (kg): the wheels, and the engine through the
/// gearing when the clutch is closed. Its torque at the crank, I·α, reaches the road as
///   η·i·I·α / r = η·I·i²/r² · a      (i = i_g·i_f, α = i·a/r)
/// so it adds η·I·i²/r²: 0.85 × 0.25 × 15.1² / 0.322² = 470 kg in the R8's 1st, 21 kg in 6th;
/// its wheels add Σ I/r² = 51 kg in every gear.
double rotatingMassKg(const LapTimeCar& car, const WheelDrive& drive);

/// Rolling resistance on the flat at `speed_mps` (N): C_rr × (weight + downforce).
double rollingResistanceN(const LapTimeCar& car, double speed_mps);

struct TopSpeed {
  double speed_mps = 0;  ///< Where the best gear's pull first falls to drag + rolling on the flat.
  bool rev_limited = false;  ///< True where that is the top gear's rev limit, not drag.
};

/// The terminal speed on a level straight, found by scanning upward from rest and bisecting the
/// first speed where pull ≤ drag + rolling (the pull may fall off a cliff at the rev limit, so a
/// plain bisection over the whole range could miss it).
TopSpeed flatTopSpeed(const LapTimeCar& car);

}  // namespace redline
