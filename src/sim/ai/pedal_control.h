#pragma once
// Throttle and brake from the speed error e = target − v (m/s):
//   e ≥ 0             throttle = cruise + gain·e          (full 1 m/s under the target)
//   −band < e < 0     throttle = cruise + lift_gain·e     (a lift for a small overspeed)
//   e ≤ −band         brake = brake_gain·(−e − band)      (full 5 m/s beyond the band)
// The band keeps the AI from stabbing the brakes for every small overspeed.

#include "sim/ai/ai_driver_settings.h"
#include "sim/driver_input.h"

namespace redline {

/// Sets `in`'s throttle and brake for `error_mps`; leaves the rest of it alone.
void setPedals(double error_mps, const AiDriverSettings& s, DriverInput& in);

}  // namespace redline
