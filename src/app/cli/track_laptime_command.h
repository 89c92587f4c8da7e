#pragma once
// `redline track laptime T [--line racing|centre]`: the quasi-steady-state lap time of the car
// (--car, --model) round a track on its racing line or its centre line (sim/laptime/).

#include <string>

#include "app/cli/common_options.h"

namespace redline {

/// `line`: "racing" (the AI's minimum-curvature line, the car's edge at the road's edge) or
/// "centre"; anything else is bad input (exit 2).
int runTrackLaptime(const std::string& track, const std::string& line, const CommonOptions& options);

}  // namespace redline
