#pragma once
// The keyboard as a DriverInput (arrows or WASD; space the handbrake; Q/E or Z/X the gears).
// Keys are on or off, so the steering moves towards full lock at a limited rate and back to the
// centre faster, as a player's hands would, instead of stepping: at 240 Hz, 1/0.35 s of lock per
// second in, 1/0.2 s back. Pedals ramp in 0.15 s.

#include <SDL.h>

#include "sim/driver_input.h"

namespace redline {

class KeyboardDriver {
 public:
  /// One tick of `dt_s` with the keyboard as it is now.
  DriverInput tick(const Uint8* keys, double dt_s);
  /// A gear key pressed this frame (edge-triggered, from the event loop).
  void requestGear(GearRequest gear) { gear_ = gear; }

 private:
  double steer_ = 0, throttle_ = 0, brake_ = 0;
  GearRequest gear_ = GearRequest::None;
};

}  // namespace redline
