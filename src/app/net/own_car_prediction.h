#pragma once
// The window client's own car, predicted (docs/design.md, "LAN races"): simulated here, tick by
// tick at the sim's rate, from the very DriverInputs sent to the server, so the player's car
// answers the wheel at once rather than a round trip later. Each tick's input and the state
// after it are kept; when a snapshot says where the server had the car after one of those
// ticks, the two are compared, and where they differ by more than the snapshot's own rounding
// the server's state is put in at that tick (its body; the wheels, driveline and springs from
// our own history, which the snapshot does not carry) and the inputs since are simulated again.
// The gearbox too, where the two have had different gears for gear_mismatch_s: a gear request
// is an event of one tick, and one lost on the way (both its messages lost, 1 % of the time at
// 10 % loss) left the prediction a gear away from the server's car for the rest of the race,
// its driver (the AI, or a person reading the HUD) shifting from a gear the car was not in.
// The car drawn does not jump: the difference between what was drawn and the corrected
// prediction fades out over `blend_s`.
//
// The local world is the track with this car alone: contacts with the other cars are the
// server's to decide, and come back as corrections.

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <utility>

#include "app/net/race_messages.h"
#include "sim/simulation.h"
#include "sim/track/track.h"
#include "sim/vehicle/car_settings.h"
#include "sim/vehicle/car_state_snapshot.h"

namespace redline::net {

struct PredictionSettings {
  /// Below this between the server's position and ours at the same tick, no correction: the
  /// snapshot's floats and its quaternion (to 1/32767, a few mm at the car's ends) round that much (m).
  double tolerance_m = 0.02;
  /// The same for the velocity (m/s): a body that differs only in speed diverges later.
  double tolerance_mps = 0.05;
  /// The drawn car's error fades over this (s).
  double blend_s = 0.1;
  /// A correction larger than this is a reset on the server (back on the road): drawn at once (m).
  double snap_beyond_m = 4;
  /// Ticks of history kept: a snapshot older than this (a 2 s round trip) is not compared.
  std::size_t history_ticks = 480;
  /// A gear the server's car has had, at every compared tick for this long, where ours had
  /// another (s), is put into ours (OwnCarPrediction::reconcile). A shift seen at both ends
  /// differs only while one end is a few ticks ahead of the other (ticks the server skipped
  /// or held: tens of ms); past this, it is a shift one end never had. 0: never.
  double gear_mismatch_s = 0.5;
};

struct PredictionStats {
  std::int64_t compared = 0;       ///< Snapshots matched to a tick of our history.
  std::int64_t corrections = 0;    ///< Of them, those that put the server's state in.
  std::int64_t resimulated_ticks = 0;
  double max_error_m = 0;          ///< The largest position error seen at a compared tick (m).
  double sum_error_m = 0;          ///< Over the compared ticks (m): mean = sum / compared.
  std::int64_t missed = 0;         ///< Snapshots whose tick was not (or no longer) in our history.
  /// Compared snapshots whose gear (in gear, not neutral: put_back_watch.h's) was not ours at
  /// that tick, and the times ours was made the server's (gear_mismatch_s).
  std::int64_t gear_mismatched = 0;
  std::int64_t gear_corrections = 0;
};

/// What the drawn car is made of after a tick, as a value: the window's frame loop draws from a
/// copy of it (net_window_thread.h) while the network thread steps the prediction on.
struct DrawnCar {
  VehicleState previous, state;  ///< After the last tick but one, and after the last.
  Vec3 offset_m;                 ///< The last correction's error, drawn less corrected (m).
  std::array<double, 4> offset_rotation{0, 0, 0, 1};
  std::uint32_t tick = 0, corrected_at_tick = 0;
  double tick_s = 1.0 / 240, blend_s = 0.1;

  /// The car `alpha` of the way from `previous` to `state`, with what is left of the error
  /// (it fades linearly over blend_s of ticks).
  [[nodiscard]] VehicleState at(double alpha) const;
};

class OwnCarPrediction {
 public:
  /// `car` as the server drives it (RaceField::carFor), at `pose` (the grid slot's).
  OwnCarPrediction(const Track& track, const CarSettings& car, const Pose& pose, int tick_hz,
                   PredictionSettings settings = {});

  /// The car at rest at `pose`, its history forgotten (the grid slot the race start gives).
  void placeAt(const Pose& pose);
  /// Client tick `tick` (one more than the last) with the input sent for it.
  void step(std::uint32_t tick, const DriverInput& input);
  /// The server had the car at `server` after our tick `applied_tick`'s input (Snapshot::input_ack).
  /// A tick we have not simulated yet (the server ran on our last input while we stalled) is
  /// kept, the newest such only, and compared when we get there.
  void reconcile(std::uint32_t applied_tick, const CarSnapshot& server);
  /// The car to draw `alpha` of the way from the last tick but one to the last, with what is
  /// left of the last correction's error (it fades linearly over blend_s of ticks).
  [[nodiscard]] VehicleState drawn(double alpha) const { return drawnCar().at(alpha); }
  [[nodiscard]] DrawnCar drawnCar() const;

  [[nodiscard]] const VehicleState& state() const { return sim_->vehicle(0).state(); }
  [[nodiscard]] const VehicleState& previous() const { return previous_; }
  [[nodiscard]] const PredictionStats& stats() const { return stats_; }
  [[nodiscard]] std::uint32_t tick() const { return tick_; }

 private:
  struct Entry {
    std::uint32_t tick = 0;
    DriverInput input;
    CarStateSnapshot after;
  };

  PredictionSettings settings_;
  std::unique_ptr<Simulation> sim_;
  std::deque<Entry> history_;
  PredictionStats stats_;
  std::uint32_t tick_ = 0;
  VehicleState previous_;
  // The last correction's error, drawn pose minus corrected (position, m; rotation quaternion).
  Vec3 offset_m_;
  std::array<double, 4> offset_rotation_{0, 0, 0, 1};
  std::uint32_t corrected_at_tick_ = 0;
  std::optional<std::pair<std::uint32_t, CarSnapshot>> ahead_;
  /// The first compared tick of the gears' present disagreement, if they disagree.
  std::optional<std::uint32_t> gear_mismatch_since_;
  double dt_s_;
};

}  // namespace redline::net
