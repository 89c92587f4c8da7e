#include "sim/ai/gear_choice.h"

#include <algorithm>

#include "core/units.h"

namespace redline {

GearRequest chooseGear(const CarLimits& l, const VehicleState& s, double downshift_margin_rpm) {
  const int gears = static_cast<int>(l.overall_ratios.size());
  if (gears == 0 || s.shifting || s.gear < 0) return GearRequest::None;
  if (s.gear == 0) return GearRequest::Up;  // Off the grid: a manual box starts in neutral.
  // The engine's speed in gear g (1-based) at the road speed, the clutch locked (rev/min).
  const double wheel_radps = std::max(0.0, s.forward_speed_mps) / l.wheel_radius_m;
  auto rpm = [&](int g) { return wheel_radps * l.overall_ratios[static_cast<std::size_t>(g - 1)] / units::kRpmToRadPerS; };
  if (s.gear < gears && rpm(s.gear) > l.upshift_rpm) return GearRequest::Up;
  if (s.gear > 1 && rpm(s.gear - 1) < l.upshift_rpm - downshift_margin_rpm) return GearRequest::Down;
  return GearRequest::None;
}

}  // namespace redline
