#pragma once
// `track laptime --trace FILE.csv`: the lap-time simulation point by point, for plotting the
// speed trace, the gears and what limits the car where (as OptimumLap's channels).

#include <string>

#include "core/error.h"
#include "sim/laptime/lap_path.h"
#include "sim/laptime/laptime_car.h"
#include "sim/laptime/laptime_solver.h"

namespace redline {

/// Header `distance_m,time_s,speed_kmh,gear,rpm,lat_g,long_g,curvature_1pm,limit`, one row per
/// point of the path; long_g is the step's from that point to the next. Written to a temporary
/// name and renamed into place; an Error names the file when it cannot be written.
Result<bool> writeLaptimeTrace(const std::string& path, const LapPath& lap_path, const LapTimeCar& car,
                               const LapTimeResult& lap);

}  // namespace redline
