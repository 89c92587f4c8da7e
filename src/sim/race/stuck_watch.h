#pragma once
// When a car is put back on the road by itself: slower than 1 m/s, going the wrong way, or on
// its side, for more than 4 s (and not in the first 4 s of the run). The headless race and the
// game's session use this one rule, so a session the game recorded re-simulates in `redline
// replay` exactly.
//
// The wrong way (TrackProgress::wrongWay) is the AI's alone. Turned round at speed (spun in a
// tangle), the AI drives on the way it faces at its line's speed, steering at the grip limit to
// turn and glancing off the outer wall: on the short loop, a car turned round at 24-38 m/s drove
// 150-400 m backwards at 20-37 m/s before it was stuck (the LAN bot's prediction and AI, turned
// round by a snapshot; 2026-12-21), and a car that meets the field head-on is shoved on, never
// slow for 4 s. Put back on the road, it faces the lap's way.
//
// A car a person drives is put back only when it is on its side. Stopped, it stays where it
// is: its driver may be slow off the line, reversing out of a corner, or reading the hint
// (stuck_hint.h) that Backspace puts it back. Putting it back for them would void the lap they
// are on for a pause they chose.

#include "sim/vehicle/vehicle_state.h"

namespace redline {

class StuckWatch {
 public:
  static constexpr double kStuckSpeedMps = 1.0;
  static constexpr double kStuckAfterS = 4.0;
  static constexpr double kUpsetUpZ = 0.3;

  StuckWatch() = default;
  /// `driven_by_person`: put back only when upset, never for standing still or the wrong way.
  explicit StuckWatch(bool driven_by_person) : driven_by_person_(driven_by_person) {}

  /// After each tick, with whether the car is going the wrong way (TrackProgress::wrongWay)
  /// and the run's time (s); true when the car should be reset now.
  bool update(const VehicleState& state, bool wrong_way, double now_s, double dt_s) {
    const bool slow = !driven_by_person_ && groundSpeedMps(state) < kStuckSpeedMps;
    const bool backwards = !driven_by_person_ && wrong_way;
    stuck_s_ = (slow || backwards || state.up_z < kUpsetUpZ) ? stuck_s_ + dt_s : 0;
    if (stuck_s_ > kStuckAfterS && now_s > kStuckAfterS) {
      stuck_s_ = 0;
      return true;
    }
    return false;
  }

 private:
  bool driven_by_person_ = false;
  double stuck_s_ = 0;
};

}  // namespace redline
