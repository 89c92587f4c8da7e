#pragma once
// A replay is the initial config plus the input stream (shared/DESIGN.md, "The loop"): what
// `redline drive --record F` saves and `redline replay F` runs again. It carries the car file's
// own bytes, so it replays the setup that was driven even after the car file changes, and the
// recorded outcome, so a replay can tell when it no longer reproduces the run.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/ai/difficulty.h"
#include "sim/driver_input.h"
#include "sim/race/race_control_settings.h"

namespace redline {

/// How the recorded run ended, so that a replay can check that its re-simulation ends the same
/// way: a header that says 2 laps over the inputs of 1 would otherwise replay "correctly".
enum class ReplayEnding : std::uint8_t {
  RaceOver = 0,  ///< The race ran to its end (every car finished, or its time ran out): `drive --record`.
  Stopped = 1,   ///< Stopped before the race was over: a game session saved on quitting.
  Unknown = 2,   ///< Format version 1, which did not say.
};

/// The AI one car (or the field) was given, as the race was set up (format 4): its level and
/// the share of the tires' grip it planned with, which the game spreads between neighbours on
/// the grid (app/game/opponents.h). The AI drivers' inputs are in the file; what the field
/// still takes from its AI settings is the racing line a rolling start sets each car's speed
/// from, and each car's own line and speed profile, built as they were.
struct ReplayAi {
  Difficulty level = Difficulty::Pro;
  double grip_margin = AiDriverSettings{}.grip_margin;

  friend bool operator==(const ReplayAi&, const ReplayAi&) = default;
};

struct Replay {
  // The run's settings.
  std::string track;              ///< The --track argument as recorded (a name or a path).
  std::uint64_t track_hash = 0;   ///< contentHash of the track spec's bytes when recorded.
  std::string car;                ///< The --car argument as recorded, for messages and records.
  std::string car_toml;           ///< The car file's bytes: the setup that was driven.
  std::string model;              ///< "sim" or "classic".
  int laps = 1;
  int cars = 1;
  int tick_hz = 240;
  bool rolling_start = true;
  std::uint64_t seed = 0;
  ReplayEnding ending = ReplayEnding::RaceOver;
  /// Per car: driven by a person (a game session) rather than the AI. The sim puts a person's
  /// car back on the road only when it is upset (stuck_watch.h), so a replay must say whose it
  /// was. Format version 3; empty (nobody) before it.
  std::vector<bool> driven_by_person;
  /// Race control's rules the race was run to (race_control.h), format 4; none: no race
  /// control (a time trial, practice, `drive` without --standing-start), and none before
  /// format 4. Its laps and standing_start are not read: the header's laps and rolling_start
  /// are the race's.
  std::optional<RaceControlSettings> race_control;
  /// Each car's driver, for race control's classification (format 4; empty before it: the
  /// field's names, field_names.h).
  std::vector<std::string> names;
  /// The field's AI and each car's (format 4; before it, the default AI for every car).
  ReplayAi field_ai;
  std::vector<ReplayAi> car_ai;
  /// The car the game followed, the player's (format 4; 0 before): the viewer's camera.
  int player = 0;
  /// Per car, the tick before whose step the game took it out of the race (the player quit
  /// mid-race: race control's retire), −1 for a car nobody took out; race control retires it
  /// there again when the replay is re-simulated, so it is classified as it was (a DNF).
  /// Format 5; empty (none) before it. Race control's own retirements (no progress) are not
  /// here: the re-simulation makes them itself.
  std::vector<std::int64_t> retire_tick;

  /// Every car's input for every tick, tick after tick: inputs[tick * cars + car].
  std::vector<DriverInput> inputs;

  // The recorded run's outcome.
  std::uint64_t state_hash = 0;
  std::vector<std::vector<double>> lap_times_s;  ///< Per car, per lap (s), bit-exact.

  [[nodiscard]] std::int64_t ticks() const {
    return cars > 0 ? static_cast<std::int64_t>(inputs.size()) / cars : 0;
  }
};

}  // namespace redline
