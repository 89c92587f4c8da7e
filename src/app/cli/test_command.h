#pragma once
// `redline test accel|brake|skidpad|topspeed|drift|fishhook|lanechange|stepsteer|ingear|all`: the proving-ground scenarios.

#include <string>

#include "app/cli/common_options.h"
#include "app/cli/result_json.h"
#include "sim/vehicle/car_settings.h"
#include "sim/vehicle/vehicle_model.h"

namespace redline {

inline const char* const kTestNames[] = {"accel", "brake", "skidpad", "topspeed", "drift", "fishhook", "lanechange", "stepsteer", "ingear", "soak-rollover", "all"};

/// Runs scenario `name` and returns its JSON object. "all" runs accel, brake, skidpad, topspeed,
/// drift and ingear, keyed by name (not fishhook, lanechange and stepsteer; soak-rollover is its own
/// command, runSoakRolloverCommand).
Json runTestScenario(const std::string& name, const CarSettings& car, VehicleModel model);

int runTestCommand(const std::string& name, const CommonOptions& options);

}  // namespace redline
