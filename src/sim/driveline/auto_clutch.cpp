#include "sim/driveline/auto_clutch.h"

#include <algorithm>

namespace redline {
namespace {
constexpr double kSlipAboveIdle = 1.2;   // A gentle start slips the clutch at 120% of idle.
constexpr double kBiteWidthRpm = 1000;   // Engagement goes 0 → 1 over this many rpm.
constexpr double kOpenBelowIdle = 0.9;   // A closed clutch opens below 90% of idle (no stall).
constexpr double kCreepThrottle = 0.02;  // Below this pedal an open clutch stays open.
}  // namespace

double AutoClutch::update(const ClutchSettings& clutch, const EngineSettings& engine,
                          bool drive_engaged, double rpm, double throttle, bool locked,
                          double pedal, double dt_s) {
  double target = 0;
  if (drive_engaged) {
    const double gentle = kSlipAboveIdle * engine.idle_rpm;
    const double slip_rpm = gentle + std::clamp(throttle, 0.0, 1.0) * (clutch.launch_rpm - gentle);
    // With the throttle closed a stationary car does not creep: the clutch waits for the pedal.
    // But a moving car's engine, after a change down under braking rev-matched to the road above
    // the bite (rpm ≥ rpm_slip + ½·bite), closes it: left open, the engine idled down through
    // every braking zone (Greeble City: 4th, 4900 → 930 rpm at 178 → 142 km/h) and the clutch,
    // closing on the throttle at the apex, dragged the car 0.3 g back (2-3 km/h under the AI's
    // plan at every corner's minimum, 0.77 throttle).
    const double bite = std::clamp(0.5 + (rpm - slip_rpm) / kBiteWidthRpm, 0.0, 1.0);
    const double progressive = throttle > kCreepThrottle ? bite : (bite >= 1.0 ? 1.0 : 0.0);
    target = locked && rpm > kOpenBelowIdle * engine.idle_rpm ? 1.0 : progressive;
  }
  // Opens at once, closes over engage_time_s.
  engagement_ = target < engagement_ ? target
                                     : std::min(target, engagement_ + dt_s / clutch.engage_time_s);
  return std::min(engagement_, 1.0 - std::clamp(pedal, 0.0, 1.0));
}

}  // namespace redline
