#pragma once
// The speed the AI aims for now: the slowest of its speed profile over the next moments (so it
// brakes in time for what comes), less a share for being off its line, and no faster than the
// traffic allows.

#include "sim/ai/ai_driver_settings.h"
#include "sim/ai/line_position.h"
#include "sim/ai/racing_line.h"
#include "sim/track/centerline.h"

namespace redline {

/// Target speed (m/s) at `speed_mps`, shifted `shift_m` off the line, under `speed_cap_mps`.
double targetSpeedMps(const Centerline& c, const RacingLine& r, const AiDriverSettings& s, const LinePosition& at,
                      double speed_mps, double shift_m, double speed_cap_mps);

/// The deceleration the profile plans where the car will be `anticipation_s` from now, the
/// point whose speed the brakes are being applied for: (v_j² − v_j+1²) / (2·step_j), 0 where the
/// profile holds or gains speed (m/s²).
double plannedDecelMps2(const Centerline& c, const RacingLine& r, const AiDriverSettings& s, const LinePosition& at,
                        double speed_mps);

}  // namespace redline
