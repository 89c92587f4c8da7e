#pragma once
// The car a `redline server` races for a client, as its RaceField makes it (race_field.cpp's
// constructor): the sim model's shift map on, and a bot's box manual where its AI picks its own
// gears. The window client predicts this car, not the car file's, or every gear change would
// be a correction. tests/app/net/own_car_prediction_test.cpp holds the two to the same car.

#include "sim/ai/ai_driver_settings.h"
#include "sim/vehicle/car_settings.h"

namespace redline::net {

/// `person`: a person drives it (Hello::bot false); `ai`: the server's AI settings (Pro).
CarSettings raceCarFor(const CarSettings& car, bool person, const AiDriverSettings& ai);

}  // namespace redline::net
