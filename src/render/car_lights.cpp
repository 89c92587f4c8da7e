#include "render/car_lights.h"

#include <algorithm>

#include "assets/car_body_mesh.h"

namespace redline {

CarLightLevels carLightLevels(const VehicleState& car) {
  CarLightLevels l;
  l.head = 1.0f;
  l.tail = car.brake_input > kBrakeLightPedal ? 1.0f : kTailRunningShare;
  l.reverse = car.gear == -1 ? 1.0f : 0.0f;
  return l;
}

int carDetailLevel(QualityPreset preset, double distance_m) {
  int finest = 0;
  if (preset == QualityPreset::Medium) finest = 1;
  if (preset == QualityPreset::Low || preset == QualityPreset::Auto) finest = kCarLevels - 1;
  const int by_distance = distance_m > 50 ? 2 : distance_m > 20 ? 1 : 0;
  return std::clamp(std::max(finest, by_distance), 0, kCarLevels - 1);
}

}  // namespace redline
