#pragma once
// Stores the player's laps as the race runs: RaceOptions::on_lap calls onLap the tick a lap is
// completed, and the lap is committed before the race steps again, so a run killed mid-race
// keeps every lap it had finished.
//
// Only the first car (the player's; today the AI drives it) is recorded, under --name. The other
// cars of a --cars K race are the field, not entrants of the board: storing them would fill every
// leaderboard with the AI's laps.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "assets/records/lap_store.h"
#include "sim/race/race.h"

namespace redline {

/// What every lap of one run shares.
struct RunIdentity {
  std::string driver;
  std::string car;
  std::string model;
  std::uint64_t setup_hash = 0;
  bool modified = false;
  std::string track;
};

class LapRecorder {
 public:
  LapRecorder(LapStore& store, RunIdentity run) : store_(&store), run_(std::move(run)) {}

  /// A lap counts when the car was not put back on the road during it: a reset moves the car,
  /// so the lap was not driven. Wall contacts are kept with the lap; they do not void it.
  void onLap(int car, const LapRecord& lap, const CarRaceResult& so_far);

  /// Called after each lap is committed, with its row id (the kill test's report of what was on
  /// disk).
  std::function<void(const StoredLap& lap, std::int64_t id)> on_committed;

  [[nodiscard]] int committed() const { return committed_; }
  /// The first failure to store a lap; later laps are not attempted.
  [[nodiscard]] const std::optional<Error>& error() const { return error_; }

 private:
  LapStore* store_;
  RunIdentity run_;
  int committed_ = 0;
  int resets_before_ = 0;     // The car's resets when its previous lap ended.
  int wall_hits_before_ = 0;  // Likewise its wall contacts.
  std::optional<Error> error_;
};

/// The current time as ISO 8601 UTC to the second, e.g. "2026-12-13T05:37:39Z".
std::string utcNowIso8601();

/// `lap` of `run` as the lap store keeps it, dated now.
StoredLap storedLap(const RunIdentity& run, const LapRecord& lap, int wall_hits);

}  // namespace redline
