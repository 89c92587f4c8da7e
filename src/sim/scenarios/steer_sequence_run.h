#pragma once
// One car on a track, set moving along the road at a speed, fed a given steering sequence tick by
// tick while a speed hold works the pedals, and watched for wheel lift and rollover
// (rollover_meter.h). The rollover soak (`redline test soak-rollover`) runs a thousand of these
// with keyboard-ramped steering made by the input layer.

#include <cstddef>
#include <functional>
#include <vector>

#include "sim/scenarios/scenario_options.h"
#include "sim/track/track.h"

namespace redline {

struct SteerSequenceStart {
  int centerline_index = 0;  ///< Where on the lap the car starts, heading along the road.
  double offset_m = 0;       ///< Left of the centre line (m).
  double speed_kmh = 100;
};

struct SteerSequenceRun {
  double max_wheel_lift_mm = 0;
  bool rolled = false;
  double min_up_z = 1;
  int nan_resets = 0;
};

/// Runs `steer` (one input a tick, -1..1) from `start`, then `settle_s` more with the wheel
/// straight. `watch`, where given, sees the simulation after each of those ticks (0 the first).
using SteerSequenceWatch = std::function<void(Simulation&, std::size_t tick)>;
SteerSequenceRun runSteerSequence(const Track& track, const CarSettings& car,
                                  const ScenarioOptions& options, const SteerSequenceStart& start,
                                  const std::vector<float>& steer, double settle_s = 2.0,
                                  const SteerSequenceWatch& watch = {});

}  // namespace redline
