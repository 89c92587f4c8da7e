#pragma once
// How a client tells that the race server put its car back on the road (RaceField::putBack:
// stuck, upset, over a wall, or the AI's going the wrong way; sim/race/stuck_watch.h), so that
// the AI driving its predicted car rejoins its line from there (AiDriver::rejoin) rather than
// steer on from where it was (its line offset and steering state) and back into the wall. The
// headless client (race_client.cpp) and the window's autopilot (net_window_thread.cpp) both
// watch with this. Three signs, any one enough:
//  1. between two snapshots, the server's car moved farther than its speed in either allows
//     (by kSlackM: well above a snapshot's rounding, millimetres, and the speed's change over a
//     snapshot's 33 ms) — put on the road's centre, a few metres away, at rest;
//  2. mid-race, the server's car is in neutral (SimVehicle::resetTo resets the gearbox; a manual
//     box starts there, as on the grid) while the prediction is in gear, after a snapshot has
//     shown it in gear. The prediction takes the server's body at a correction but keeps its own
//     gearbox: still in gear, its AI (which picks its own gears) asked for none, the server's car
//     sat in neutral with its engine revving, was put back every 4 s for standing still, and was
//     retired 30 s on (7 of 8 cars retired in one lossy run). So the prediction is put back the
//     same way, in neutral, at rest on the road's pose there, and the AI asks for first;
//     The same when our first gear never reached the server: the server's car still in neutral
//     kLostGearS after the prediction went into gear with it not yet seen in gear (off the
//     grid, or after a put-back). Each tick's input goes in two messages, both lost 1 % of the
//     time at 10 % loss, and a lost Up from neutral is never asked again by an AI whose car is
//     in gear: the pole car sat in neutral all race in one lossy run (26 resets, retired, and
//     the car behind it too);
//  3. the predicted car moved more than kJumpM in one tick: a correction brought a put-back in
//     that the first two missed (a snapshot lost on the way).

#include <cstdint>
#include <optional>

#include "app/net/race_messages.h"
#include "core/vec3.h"
#include "sim/track/track.h"
#include "sim/vehicle/pose.h"

namespace redline::net {

class PutBackWatch {
 public:
  /// Sign 3's jump of the predicted car in one tick (m): a car stuck against a wall is put on
  /// the road's centre a few metres away, and no tick's driving moves it a metre.
  static constexpr double kJumpM = 8;
  /// Sign 1's slack over what the speeds allow between two snapshots (m).
  static constexpr double kSlackM = 1;
  /// Sign 2's wait, not yet seen in gear, for our Up to show in the server's car (s): a round
  /// trip (0.3 s through the tests' lossy relay) and a snapshot's interval, with room for a
  /// loaded machine's lateness.
  static constexpr double kLostGearS = 1.0;

  /// `tick_s`: the server's tick (s), to turn two snapshots' ticks into time.
  PutBackWatch(const Track& track, double tick_s) : track_(&track), tick_s_(tick_s) {}

  /// Each snapshot of our car (its server tick and the race's phase), after the prediction has
  /// reconciled with it, and the prediction's gear then. Where the server's car sat in neutral
  /// mid-race (sign 2), returns the pose to put the prediction at (at rest, in neutral).
  std::optional<Pose> onSnapshot(std::uint32_t tick, RacePhase phase, const CarSnapshot& mine, int predicted_gear);
  /// Each tick, before the AI drives, with the predicted car's position: true when the AI should
  /// rejoin its line now (any sign since the last tick that said so).
  bool rejoinNow(const Vec3& predicted);

  [[nodiscard]] int rejoins() const { return rejoins_; }
  /// Times sign 2 put the prediction back.
  [[nodiscard]] int putBackInNeutral() const { return put_back_in_neutral_; }

 private:
  const Track* track_;
  double tick_s_;
  std::optional<std::pair<std::uint32_t, CarSnapshot>> last_snapshot_;
  std::optional<Vec3> last_predicted_;
  bool due_ = false;
  /// Until a snapshot shows the server's car in gear (our Up reached it), its neutral is not a
  /// put-back: off the grid (it starts there), or after the prediction was put back with it.
  bool awaiting_gear_ = true;
  /// Meanwhile, the server tick of the first snapshot racing with the prediction in gear.
  std::optional<std::uint32_t> awaiting_since_tick_;
  int rejoins_ = 0;
  int put_back_in_neutral_ = 0;
};

}  // namespace redline::net
