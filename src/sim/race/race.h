#pragma once
// A headless race: K cars on a track, each driven by the AI, with lap timing, Wrong Way and wall
// contacts counted per car. Written once here for `redline drive`, the tests and the game's
// fallback.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/ai/ai_driver.h"
#include "sim/driver_input.h"
#include "sim/race/race_control.h"
#include "sim/tick_phase_timer.h"
#include "sim/track/track.h"
#include "sim/track/track_progress.h"
#include "sim/vehicle/vehicle_model.h"
#include "sim/vehicle/vehicle_state.h"

namespace redline {

/// One telemetry sample of the first car (shared/CLI.md: --telemetry).
struct TelemetrySample {
  double t_s = 0;
  int lap = 1;                ///< The lap being driven, 1-based.
  double distance_m = 0;      ///< Odometer since the start (m).
  double lap_distance_m = 0;  ///< Along the current lap (m).
  double speed_kmh = 0;
  double rpm = 0;
  int gear = 0;
  double throttle = 0, brake = 0, steer = 0;  ///< The driver's inputs (-).
  double lat_g = 0, long_g = 0;
  double x_m = 0, y_m = 0, z_m = 0;
  bool wrong_way = false;
  /// The car's centre left of the road's centre (m), its racing line's offset there (m), and
  /// the line's planned speed there (km/h): the AI's cross-track error is offset − line offset.
  double offset_m = 0, line_offset_m = 0, plan_kmh = 0;
  double half_width_m = 0;  ///< The road's half width there (m).
  bool touching_wall = false;
};

struct CarRaceResult;

struct RaceOptions {
  int laps = 1;
  int cars = 1;
  VehicleModel model = VehicleModel::Sim;
  int tick_hz = 240;
  /// The cars roll off the grid at the racing line's speed there and the timing starts at the
  /// line, so every lap is a flying lap; otherwise a standing start with lap 1 timed from it.
  bool rolling_start = true;
  /// Record the first car's telemetry every this many ticks (0: none). 4 at 240 Hz is 60 Hz.
  int telemetry_every_ticks = 0;
  /// Whose telemetry (0-based; the first car by default): a car in a pack, to see it in traffic.
  int telemetry_car = 0;
  /// Where > 0, the race stops after this many ticks, finished or not: the first seconds of a
  /// long race, deterministically (the golden hashes pin a 24-car race's first 30 s, which
  /// ASan can run in seconds rather than minutes).
  std::int64_t max_ticks = 0;
  AiDriverSettings ai;
  /// Where not empty, car i's AI plans with ai_per_car[i] (FieldOptions'): a game's race, or
  /// its replay.
  std::vector<AiDriverSettings> ai_per_car;
  /// Where set, the race is run to race control's rules (race_control.h): with rolling_start
  /// false, a standing start under the lights with the AI held on the brake until they go out;
  /// the chequered flag for the leader, every other car finishing at its next crossing; the
  /// race ends when race control is Done and RaceResult::race holds the classification. Its
  /// `laps` and `standing_start` are taken from here. Unset (the default): the race ends when
  /// every car has done `laps` counted laps, as before.
  std::optional<RaceControlSettings> race_control;
  /// The drivers' names for race control; fieldNames() for those not given.
  std::vector<std::string> names;
  /// Where true, car i was driven by a person (a game session replayed): FieldOptions.
  std::vector<bool> driven_by_person;
  /// Where car i's entry is ≥ 0, race control retires it before that tick (FieldOptions): the
  /// player who quit a game's race, replayed.
  std::vector<std::int64_t> retire_at_tick;

  // Hooks for replays and records. The sim stays free of files: the app decides what to do with
  // what these see. All are optional; without them the race is the AI's, as before.

  /// Where set, every car's input for tick `tick` (0-based) comes from here instead of the AI
  /// drivers (a replay). Returns false when it has no input for that tick; the race ends there.
  std::function<bool(std::int64_t tick, std::vector<DriverInput>& inputs)> input_source;
  /// Sees every car's input of each tick, just before the step (a replay recorder).
  std::function<void(std::int64_t tick, const std::vector<DriverInput>& inputs)> on_inputs;
  /// Called the tick a car completes a lap, with the car's result so far (the lap included), so
  /// a record can be kept as the race goes rather than only at its end.
  std::function<void(int car, const LapRecord& lap, const CarRaceResult& so_far)> on_lap;
  /// Sees the first car after every tick: the time (s), its state, and whether its chassis
  /// touches a wall or another car, for the force-feedback signal (drive --ffb-log).
  std::function<void(double t_s, const VehicleState& state, bool in_contact)> on_first_car;
  /// Where set, told which part of the tick the race is in (a profiler: bench --race). It
  /// changes nothing in the race; the sim still reads no clock.
  TickPhaseTimer* phase_timer = nullptr;
};

struct CarRaceResult {
  std::vector<LapRecord> laps;
  std::optional<double> best_lap_s;
  double distance_m = 0;
  double max_speed_kmh = 0;
  int wall_hits = 0;
  int car_contacts = 0;       ///< Times the car came into contact with another car.
  int wrong_way_events = 0;
  int resets = 0;             ///< Times the car was put back on the road (stuck, upside down or off it).
  int off_road_resets = 0;    ///< Of those, times it had left the walled road; each voids its lap.
  bool finished = false;
};

struct RaceResult {
  std::string track;
  std::vector<CarRaceResult> cars;
  double sim_seconds = 0;
  std::uint64_t state_hash = 0;
  std::vector<TelemetrySample> telemetry;
  /// The input source (a replay) ran out before the race was over; false when the race ended by
  /// its own rules (every car finished, or its time ran out).
  bool inputs_ran_out = false;
  /// With RaceOptions::race_control: the classification when the race stopped.
  std::optional<RaceClassification> race;
};

struct FieldOptions;
/// The field runRace makes of `options` (race_field.h): the game's replay viewer builds the
/// same field from a replay as `redline replay` does.
FieldOptions fieldOptionsFor(const RaceOptions& options);

RaceResult runRace(const Track& track, const CarSettings& car, const RaceOptions& options);

}  // namespace redline
