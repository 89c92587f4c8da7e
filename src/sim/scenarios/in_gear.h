#pragma once
// In-gear acceleration, as evo times it: the car rolling in one gear with the throttle pinned,
// timed between two road speeds with no shift (50–70 mph in 4th, 110–130 mph in 6th). It reads
// the engine's curve through one ratio, drag and rolling resistance, and no launch or shift.

#include <cstdint>
#include <optional>

#include "sim/scenarios/scenario_options.h"

namespace redline {

/// One in-gear run: what it was asked and what it measured over its timed interval.
struct InGearRun {
  int gear = 0;                ///< The gear it was held in.
  double from_mps = 0;         ///< The clock starts as the car passes this speed (m/s)...
  double to_mps = 0;           ///< ...and stops as it passes this one (m/s).
  std::optional<double> time_s;  ///< None: the car never reached to_mps.
  int min_gear = 0;            ///< Lowest and highest engaged gear seen while timed.
  int max_gear = 0;
  bool shifted = false;        ///< A shift began while timed (it must not).
  bool speed_monotonic = true; ///< The speed never fell from one tick to the next while timed.
  double rpm_from = 0;         ///< Engine speed at the two marks (rev/min).
  double rpm_to = 0;
  std::uint64_t state_hash = 0;
};

struct InGearResult {
  InGearRun fourth_50_70_mph;
  InGearRun sixth_110_130_mph;
  std::uint64_t state_hash = 0;  ///< Both runs' final states, hashed in order.
};

/// Rolls the car in `gear` at a steady speed just under `from_mps`, then pins the throttle and
/// times it from `from_mps` to `to_mps`.
InGearRun runInGear(const CarSettings& car, const ScenarioOptions& options, int gear,
                    double from_mps, double to_mps);

/// evo's two in-gear figures: 50–70 mph in 4th and 110–130 mph in 6th.
InGearResult runInGearTests(const CarSettings& car, const ScenarioOptions& options);

}  // namespace redline
