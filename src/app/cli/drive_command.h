#pragma once
// `redline drive`: a headless race with the AI driver (shared/CLI.md, "Headless races"). Every
// valid lap of the first car goes into the lap records as it is completed; --record saves the
// run as a replay.

#include <string>

#include "app/cli/common_options.h"
#include "sim/ai/difficulty.h"
#include "sim/race/race.h"
#include "app/scr/scr_race.h"

namespace redline {

/// The name the first car's laps are stored under without --name. The AI drives it (--driver
/// auto is the only driver so far), so its laps say so rather than claim a person drove them.
inline constexpr const char* kDefaultDriverName = "AI";

struct DriveOptions {
  int laps = 1;              ///< --laps
  int cars = 1;              ///< --cars
  std::string telemetry;     ///< --telemetry F.csv (empty: none)
  int telemetry_car = 1;     ///< --telemetry-car N: whose telemetry, 1-based (the first car by default)
  std::string ffb_log;       ///< --ffb-log F.csv (empty: none)
  std::string feedback = "none";  ///< --feedback none|falcon-sim: the log's device (ffb_log.h)
  std::string record;        ///< --record F (empty: no replay)
  std::string name = kDefaultDriverName;  ///< --name DRIVER
  std::string db;            ///< --db F (empty: the default records database)
  /// --standing-start: off the grid under the start lights, run to race control's rules
  /// (sim/race/race_control.h); the JSON adds "race" with the classification.
  bool standing_start = false;
  std::string difficulty = "pro";  ///< --difficulty novice|amateur|pro|alien
  /// --driver auto|scr: scr drives the first --scr-clients cars by SCR clients over UDP
  /// (app/scr/scr_drive_command.h).
  std::string driver = "auto";
  ScrServerOptions scr;  ///< --port, --scr-clients, --scr-address, --scr-timeout-ms, ...
  std::string connect;  ///< --connect HOST:PORT: race on a `redline server` (drive_connect.h)
  /// --server HOST:PORT: each of the first car's laps also goes to this leaderboard server, with
  /// the run's replay, after the race (the JSON adds "board").
  std::string server;
};

int runDriveCommand(const DriveOptions& drive, const CommonOptions& options);

/// The headless race `drive` asks for (laps, cars, model, the AI's difficulty; with
/// --standing-start, race control with the lights' hold from --seed), as every `drive` runs it.
RaceOptions driveRaceOptions(const DriveOptions& drive, VehicleModel model, Difficulty difficulty, std::uint64_t seed);

}  // namespace redline
