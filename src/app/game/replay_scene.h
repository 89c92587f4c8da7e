#pragma once
// A replay file read and checked against what it needs: its model, its own copy of the car
// file, and the track spec it was recorded on, unchanged. `redline replay` and the game's
// replay viewer both start here.

#include <string>

#include "assets/records/replay.h"
#include "core/error.h"
#include "sim/track/track.h"
#include "sim/vehicle/car_settings.h"
#include "sim/vehicle/vehicle_model.h"

namespace redline {

struct ReplayScene {
  Replay replay;
  CarSettings car;
  VehicleModel model = VehicleModel::Sim;
  Track track;
};

/// An Error naming `path` (or the track spec) and what was expected.
Result<ReplayScene> loadReplayScene(const std::string& path);

}  // namespace redline
