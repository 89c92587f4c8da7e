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
};

WheelDrive bestGearDrive(const LapTimeCar& car, double speed_mps);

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
