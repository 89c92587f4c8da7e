#pragma once
// `redline track laptime T [--line racing|centre]`: the quasi-steady-state lap time of the car
// (--car, --model) round a track on its racing line or its centre line (sim/laptime/).

#include <optional>
#include <string>

#include "app/cli/common_options.h"

namespace redline {

struct LaptimeOptions {
  std::string track;            ///< Name or spec path; empty: --track, or the default track.
  std::string line = "racing";  ///< "racing" (the AI's line) or "centre"; else bad input (exit 2).
  /// The racing line's closest approach of the car's centre to the road's edge (m); none: half
  /// the car's body width, the car's edge at the road's edge.
  std::optional<double> edge_margin_m;
  std::string trace;            ///< --trace FILE.csv: the lap point by point; empty: none.
};

int runTrackLaptime(const LaptimeOptions& laptime, const CommonOptions& options);

}  // namespace redline
