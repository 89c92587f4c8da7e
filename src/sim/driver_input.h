#pragma once
// What a driver does in one tick. Players, AI drivers, replays and tests all produce this same
// struct, so a replay is the initial config plus a stream of these (docs/design.md, "Layers and the loop").

#include <cstdint>

namespace redline {

/// A gear-selection event for one tick. Up/Down are sequential shifts (manual mode; ignored by
/// the automatic). Reverse and Forward ask for a change of direction; the gearbox applies the
/// report's reverse rules (section 4.4.2) before it engages. Neutral disengages the drive.
enum class GearRequest : std::uint8_t { None, Up, Down, Reverse, Forward, Neutral };

struct DriverInput {
  float steer = 0.0f;     ///< -1 full left .. +1 full right (fraction of the steering lock).
  float throttle = 0.0f;  ///< 0..1 accelerator pedal.
  float brake = 0.0f;     ///< 0..1 brake pedal.
  float clutch = 0.0f;    ///< 0 engaged .. 1 fully disengaged (used by the sim model).
  bool handbrake = false;
  GearRequest gear = GearRequest::None;
};

/// The same input with every value clamped to its documented range; NaN becomes 0.
DriverInput sanitized(const DriverInput& input);

}  // namespace redline
