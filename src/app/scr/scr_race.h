#pragma once
// A race whose first cars are driven by SCR clients over UDP (the competition software manual,
// arXiv 1304.1672): client i on port `port + i` drives car i, the rest are the AI's.
//
// Lockstep: each control step (20 ms of sim time, control_step.h) the server sends every client
// its car's sensors and waits for every answer before the sim runs the step's ticks, so a race
// runs as fast as its clients think and is the same race however fast they are.
//
// Faults never stop the race. A message's unusable parts are left out or clamped and counted
// (scr_wire.h). A client that does not answer within `answer_timeout_ms` misses the step: its
// car keeps its last action for it; after `hand_over_after` missed steps in a row the client is
// taken as gone and its car is HANDED TO THE AI for the rest of the race (the report says when).
// `meta 1` or `***restart***` from a client restarts the race (every client is sent
// `***restart***` and identifies again, as in TORCS); `***shutdown***` from one ends it. At the
// end every client is sent `***shutdown***`.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/scr/scr_wire.h"
#include "core/error.h"
#include "sim/race/race.h"
#include "sim/vehicle/car_settings.h"

namespace redline {

struct ScrServerOptions {
  std::string address = "127.0.0.1";  ///< Loopback unless asked (--scr-address).
  int port = 3001;                    ///< Client i listens on port + i (--port).
  int clients = 1;                    ///< The first `clients` cars are the clients' (--scr-clients).
  int answer_timeout_ms = 1000;       ///< Lockstep: the wait for each answer (--scr-timeout-ms).
  int hand_over_after = 5;            ///< Missed steps in a row before the AI takes the car.
  int connect_timeout_ms = 60000;     ///< The wait for every client to identify (--scr-connect-timeout-s).
  int max_restarts = 10;              ///< Restart requests past this many are refused (counted).
};

struct ScrClientReport {
  int car = 0;
  int port = 0;
  bool identified = false;        ///< It identified before the (last) race started.
  long identifications = 0;
  long answers = 0;               ///< Control steps it answered in time.
  long missed_answers = 0;        ///< Steps it did not.
  bool handed_to_ai = false;
  double handed_to_ai_at_s = 0;   ///< Sim time (s) of the hand-over.
  ScrFaults faults;
  std::array<double, 19> track_angles_deg{};
};

struct ScrRaceResult {
  RaceResult race;                     ///< The last race (after any restarts).
  std::vector<ScrClientReport> clients;
  std::int64_t control_steps = 0;      ///< Of the last race.
  int step_ms = 0;                     ///< The control step the race ran (ControlStep, ms of sim time).
  int restarts = 0;
  int restarts_refused = 0;
  std::optional<int> shutdown_by;      ///< The client that sent ***shutdown***.
  double wall_s = 0;                   ///< Wall time of the races (s), identification included.
  double race_wall_s = 0;              ///< Wall time from the last race's first step to its end (s).
  // Where the last race's wall time went (s): reading and formatting the sensors, waiting for
  // and reading the answers (the clients' thinking and the network), and the sim's ticks.
  double sensors_wall_s = 0, answers_wall_s = 0, sim_wall_s = 0;
};

/// Runs the race of `race` (its laps, cars, model, AI, start) with the clients of `server`.
/// An Error only for what stops it before it starts (a port taken, a bad address, more
/// clients than cars).
Result<ScrRaceResult> runScrRace(const Track& track, const CarSettings& car, const RaceOptions& race,
                                 const ScrServerOptions& server);

}  // namespace redline
