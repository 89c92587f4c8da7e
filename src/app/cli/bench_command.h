#pragma once
// `redline bench`: steps per second of Redline's vehicle model against Bullet's stock
// btRaycastVehicle carrying the same body on the same surface, timed side by side in one run.

#include "app/cli/common_options.h"

namespace redline {

struct BenchOptions {
  int cars = 1;          ///< --cars
  double seconds = 20;   ///< --seconds: sim time per timed round (s)
  int rounds = 5;        ///< --rounds: alternating rounds; medians are reported
};

int runBenchCommand(const BenchOptions& bench, const CommonOptions& options);

}  // namespace redline
