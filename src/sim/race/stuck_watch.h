#pragma once
// When a car is put back on the road by itself: slower than 1 m/s, or on its side, for more
// than 4 s (and not in the first 4 s of the run). The headless race and the game's session use
// this one rule, so a session the game recorded re-simulates in `redline replay` exactly.

#include "sim/vehicle/vehicle_state.h"

namespace redline {

class StuckWatch {
 public:
  static constexpr double kStuckSpeedMps = 1.0;
  static constexpr double kStuckAfterS = 4.0;
  static constexpr double kUpsetUpZ = 0.3;

  /// After each tick, with the run's time (s); true when the car should be reset now.
  bool update(const VehicleState& state, double now_s, double dt_s) {
    stuck_s_ = (groundSpeedMps(state) < kStuckSpeedMps || state.up_z < kUpsetUpZ) ? stuck_s_ + dt_s : 0;
    if (stuck_s_ > kStuckAfterS && now_s > kStuckAfterS) {
      stuck_s_ = 0;
      return true;
    }
    return false;
  }

 private:
  double stuck_s_ = 0;
};

}  // namespace redline
