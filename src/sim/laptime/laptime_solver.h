#pragma once
// A quasi-steady-state lap: the car at every point of the path as fast as the least of three
// limits allows (OptimumLap, TUMFTM's laptime-simulation):
//   cornering  v ≤ v_corner(κ, downforce)                                     (grip_limits.h)
//   forwards   v²ᵢ₊₁ ≤ v²ᵢ + 2·sᵢ·a,  a = min((F_engine − R)/(m + m_spin), (F_traction − R)·e/m) − g·grade
//   backwards  v²ᵢ ≤ v²ᵢ₊₁ + 2·sᵢ·d,  d = (min(F_brake,tires·e, T/r) + R)/m + g·grade
// with R drag, rolling resistance and the tires' slip-angle drag in a corner (slipDragN), e the
// friction ellipse's share √(1 − (a_y/a_y,max)²) and F_engine the best gear's pull
// (wheel_drive.h). A lap starts both passes at its slowest corner, where the speed is known, and
// runs each twice round so the loop closes; an open road runs forwards from its start speed and
// backwards from a free end. Time Σ sᵢ / v̄ᵢ with v̄ the mean of the step's ends (exact for
// constant acceleration).

#include <vector>

#include "core/error.h"
#include "sim/laptime/lap_path.h"
#include "sim/laptime/laptime_car.h"

namespace redline {

/// What holds the car back at a point.
enum class SpeedLimit { Corner, Power, Traction, Brake, RevLimit };

/// "corner", "power", "traction", "brake", "rev_limit": as the JSON and the trace name them.
const char* speedLimitName(SpeedLimit limit);

struct LapTimeResult {
  double lap_time_s = 0;
  double length_m = 0;
  std::vector<double> speed_mps;   ///< At each point (m/s).
  std::vector<double> elapsed_s;   ///< Time from point 0 to each point (s).
  std::vector<SpeedLimit> limit;   ///< What set the speed at each point.
  double max_speed_mps = 0;
  double min_speed_mps = 0;
  /// Share of the distance (by step) whose speed each limit set (-); they add to 1.
  double corner_share = 0, power_share = 0, traction_share = 0, brake_share = 0, rev_limit_share = 0;
};

/// An Error (no crash) for a bad path or car, or a car that stops on the way (a climb it cannot
/// make).
Result<LapTimeResult> simulateLap(const LapPath& path, const LapTimeCar& car);

}  // namespace redline
