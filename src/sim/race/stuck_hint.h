#pragma once
// When the player is told how to get out: the car barely moving (StuckWatch's 1 m/s) while the
// throttle is held, for 1.5 s: against a wall or beached, the player is trying and getting
// nowhere. The hint ("Backspace: back on the road") is the way out: the sim does not put a
// person's stopped car back by itself (stuck_watch.h). It goes as soon as the car moves or the
// throttle is let go.

#include "sim/driver_input.h"
#include "sim/race/stuck_watch.h"
#include "sim/vehicle/vehicle_state.h"

namespace redline {

class StuckHint {
 public:
  static constexpr double kShowAfterS = 1.5;
  static constexpr double kThrottleHeld = 0.5;

  /// After each tick, with the input that drove it; true while the hint should show.
  bool update(const DriverInput& input, const VehicleState& state, double dt_s) {
    const bool trying = input.throttle >= kThrottleHeld;
    const bool stuck = groundSpeedMps(state) < StuckWatch::kStuckSpeedMps;
    held_s_ = trying && stuck ? held_s_ + dt_s : 0;
    return showing();
  }
  [[nodiscard]] bool showing() const { return held_s_ >= kShowAfterS; }
  void reset() { held_s_ = 0; }

 private:
  double held_s_ = 0;
};

}  // namespace redline
