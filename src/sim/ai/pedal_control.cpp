#include "sim/ai/pedal_control.h"

#include <algorithm>

namespace redline {

void setPedals(double error_mps, const AiDriverSettings& s, DriverInput& in) {
  const double error = error_mps;
  if (error >= 0) {
    in.throttle = static_cast<float>(std::clamp(s.cruise_throttle + s.throttle_gain_per_mps * error, 0.0, 1.0));
  } else if (error > -s.lift_band_mps) {
    in.throttle = static_cast<float>(std::clamp(s.cruise_throttle + s.lift_gain_per_mps * error, 0.0, 1.0));
  } else {
    in.brake = static_cast<float>(std::clamp(-s.brake_gain_per_mps * (error + s.lift_band_mps), 0.0, 1.0));
  }
}

}  // namespace redline
