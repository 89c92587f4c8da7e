#include "sim/ai/banked_grip.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace redline {

BankedGrip bankedGrip(double lateral_accel_mps2, double banking_rad, double flat_limit_mps2) {
  const double g = units::kGravity;
  const double normal = g * std::cos(banking_rad) + lateral_accel_mps2 * std::tan(banking_rad);
  // The normal load never below a fifth of the weight's (as the speed profile bounds a crest's):
  // a car sliding down a steep banking, slow, is not weightless.
  const double share = std::max(0.2, normal / g);
  return {lateral_accel_mps2 - g * std::sin(banking_rad), flat_limit_mps2 * share};
}

}  // namespace redline
