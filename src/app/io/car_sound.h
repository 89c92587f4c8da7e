#pragma once
// What the synth hears of the car (audio/sound_synth.h), from the sim's state after a tick:
// rpm, the throttle as load, the largest tire slip, the speed; and the events: a gear change
// (the gear the car is in changed) and a collision (contact onset; its strength is the
// velocity change of that tick over kFullImpactMps). Pure, so it is tested without a device.

#include <optional>

#include "audio/sound_synth.h"
#include "sim/vehicle/vehicle_state.h"

namespace redline {

inline constexpr double kFullImpactMps = 3.0;  ///< A tick's velocity change of a full crunch (m/s).

SoundInputs soundInputs(const VehicleState& state, double throttle);

struct SoundEvents {
  bool shift = false;
  std::optional<double> impact;  ///< Strength 0..1.
};

/// Tracks the state tick by tick and says which events start.
class SoundEventDetector {
 public:
  SoundEvents tick(const VehicleState& before, const VehicleState& after, bool in_contact);

 private:
  bool primed_ = false, was_in_contact_ = false;
};

}  // namespace redline
