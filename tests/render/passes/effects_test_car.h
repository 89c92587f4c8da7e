// A car for the effects tests: at `speed_mps` along +y on its four wheels (road at z = 0, the
// wheels' centres 0.33 m up, track 1.6 m, wheelbase 2.6 m), nothing slipping or touching.
#pragma once

#include "sim/vehicle/vehicle_state.h"

#include <cstddef>

namespace redline::effects_test {

inline VehicleState carOnTheRoad(double speed_mps, double y_m = 0) {
  VehicleState s;
  s.velocity = {0, speed_mps, 0};
  s.position = {0, y_m, 0.5};
  for (std::size_t w = 0; w < 4; ++w) {
    WheelState& wheel = s.wheels[w];
    wheel.in_contact = true;
    wheel.visual_radius_m = 0.33;
    wheel.visual_centre = {w % 2 == 0 ? -0.8 : 0.8, y_m + (w < 2 ? 1.3 : -1.3), 0.33};
  }
  return s;
}

}  // namespace redline::effects_test
