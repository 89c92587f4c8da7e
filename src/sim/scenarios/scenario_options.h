#pragma once

#include "sim/simulation.h"
#include "sim/vehicle/vehicle_model.h"
#include "sim/world/surface.h"

namespace redline {

/// What every proving-ground scenario takes besides the car.
struct ScenarioOptions {
  VehicleModel model = VehicleModel::Sim;
  int tick_hz = kDefaultTickHz;
  /// What the proving ground is (run-off measured on its own); asphalt by default.
  Surface surface = Surface::Asphalt;
};

}  // namespace redline
