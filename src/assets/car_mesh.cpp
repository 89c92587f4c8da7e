#include "assets/car_mesh.h"

#include <utility>

#include "assets/cockpit_mesh.h"

namespace redline {

CarMeshes buildCarMeshes(const CarSettings& car) {
  CarMeshes out;
  for (int level = 0; level < kCarLevels; ++level) {
    CarLevel& l = out.levels[static_cast<std::size_t>(level)];
    CarBodyLevel body = buildCarBody(car, level);
    l.body = std::move(body.body);
    l.lamps = std::move(body.lamps);
    l.glass = std::move(body.glass);
    // One wheel for all four, sized by the front's (the rear's wider tire is its x scale).
    CarWheelMeshes wheel = buildCarWheel(car.front_wheel, level);
    l.wheel = std::move(wheel.wheel);
    l.caliper = std::move(wheel.caliper);
  }
  CockpitMeshes cockpit = buildCockpitMeshes(car);
  out.dash = std::move(cockpit.cabin);
  out.steering_wheel = std::move(cockpit.steering_wheel);
  out.needle = std::move(cockpit.needle);
  return out;
}

}  // namespace redline
