#pragma once
// Race control: the flow of one race, as a headless, deterministic state machine. It watches
// the cars (it never drives one), so any car may be the AI's or a person's.
//
//   Grid → Lights (five red lights, one a second, out after a seeded random hold)
//        → Racing (live positions, gaps, blue flags, jump starts, retirements)
//        → Chequered (shown when the leader completes the last lap; every other car finishes
//          at its next crossing of the line, lapped cars included, as in real races)
//        → CoolDown (every car has finished or is out) → Done.
// The rules and their sources are in race_control_settings.h and docs/design.md.
//
// Usage (the field, sim/race/race_field.cpp, does exactly this for the headless race and the
// game's session alike):
//
//   RaceControlSettings rules;  rules.laps = 3;  rules.seed = seed;  rules.cooldown_s = 30;
//   TrackProgress per car, started at RaceControl::lightsOutAtS(rules, sim_time_s), so that
//     lap 1 is timed from lights out;
//   std::vector<double> grid_m;  // each car's TrackProgress::lapDistanceM() on the grid
//   RaceControl control(rules, track.centerline.length(), names, grid_m, sim_time_s);
//     // names: those the caller gives (FieldOptions::names); fieldName(i) for the cars past them
//   each tick (no StuckWatch while !control.mayDrive(): standing on the grid is not stuck):
//     for each car:  AI:     input = control.mayDrive(i) ? the AI's input : holdOnGrid()
//                    person: their own input (a jump start is theirs to make, and judged)
//     sim.step(inputs);  progress[i].update(...) → lap (a counted LapRecord or none)
//     samples[i] = {progress[i].lapDistanceM(), lap ? lap->time_s : std::nullopt};
//     control.update(sim_time_s, samples);
//     HUD: control.phase(), lightsLit(), standing(i) (position, lap, gaps, blue flag,
//          status: Finished once it took the flag), order(), cars(), settings().laps
//   until control.phase() == RacePhase::Done;  then control.classification().
//   control.retire(i) takes a car out (the player quit, a car the game withdrew).
//
// Time is the caller's sim time (s), the same clock every tick; race times are from lights out.

#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sim/driver_input.h"
#include "sim/race/race_control_settings.h"
#include "sim/race/timing_points.h"

namespace redline {

enum class RacePhase { Grid, Lights, Racing, Chequered, CoolDown, Done };
enum class CarRaceStatus { Running, Finished, Retired };

/// "grid", "lights", "racing", "chequered", "cooldown", "done".
const char* racePhaseName(RacePhase phase);
/// "running", "finished", "retired".
const char* carRaceStatusName(CarRaceStatus status);

/// What race control needs of each car after a tick.
struct RaceCarSample {
  /// Along the lap from the line, in [0, length) (TrackProgress::lapDistanceM) (m).
  double lap_distance_m = 0;
  /// The time of a lap the car completed this tick, if it was one that counts (the LapRecord
  /// TrackProgress::update returned): for the best laps and the fastest lap (s). Lap 1 should
  /// be timed from lights out (start the TrackProgress at lightsOutAtS(settings, start_s)).
  std::optional<double> counted_lap_s;
  /// The car's chassis touches another car's this tick. Ground it gains while pushed, and
  /// after until it stands still again, is not its own: a car shoved off its grid slot by one
  /// behind has not jumped the start.
  bool pushed = false;
};

/// One car as the race stands now.
struct CarStanding {
  int position = 0;             ///< 1-based, by distance raced (finished cars by their finish).
  CarRaceStatus status = CarRaceStatus::Running;
  double distance_m = 0;        ///< Race distance: laps·length + lap distance (negative behind the line on the grid).
  int laps_completed = 0;       ///< Crossings of the line since the start.
  /// The lap being driven, 1-based, at most the race's laps (a finished car shows the last).
  int lap = 1;
  std::optional<double> gap_ahead_s;   ///< To the car one place ahead (s).
  std::optional<double> gap_behind_s;  ///< To the car one place behind (s).
  bool blue_flag = false;       ///< About to be lapped: let the faster car by.
  bool jump_start = false;
  double penalty_s = 0;         ///< Time penalties added to its race time (s).
  std::optional<double> best_lap_s;
  std::optional<double> finish_s;  ///< Race time when it took the flag, penalties excluded (s).
};

/// One line of the results.
struct ClassifiedCar {
  int position = 0;     ///< 1-based.
  int car = 0;          ///< Index in the field.
  std::string name;
  CarRaceStatus status = CarRaceStatus::Running;
  bool classified = false;  ///< Finished, or covered the share of the winner's laps that counts.
  int laps = 0;
  /// Race time, penalties included: to the flag, or to its last crossing for a car that did not
  /// take it; empty with no lap (s).
  std::optional<double> time_s;
  std::optional<double> best_lap_s;
  /// Behind the winner (s); 0 for the winner, empty for a car laps down (see laps_down).
  std::optional<double> gap_s;
  int laps_down = 0;
  double penalty_s = 0;
  bool jump_start = false;
};

struct FastestLap {
  int car = 0;
  std::string name;
  int lap = 0;       ///< Which lap of the race, 1-based.
  double time_s = 0;
};

struct RaceClassification {
  /// Every car took the flag or is out: the result is final.
  bool finished = false;
  std::vector<ClassifiedCar> cars;
  std::optional<FastestLap> fastest_lap;
  int jump_starts = 0;
  std::optional<double> lights_out_s;  ///< Sim time the race started (s).
};

class RaceControl {
 public:
  /// `grid_lap_distance_m`: each car's lap distance where it stands at `start_s` (one per car;
  /// a car behind the line stands at a negative race distance). Names beyond `names` come
  /// from fieldName().
  RaceControl(const RaceControlSettings& settings, double track_length_m, std::vector<std::string> names,
              std::span<const double> grid_lap_distance_m, double start_s = 0);

  /// After every tick, with the sim time then and one sample per car.
  void update(double time_s, std::span<const RaceCarSample> cars);
  /// Takes a car out of the race now (it does not finish).
  void retire(int car);

  [[nodiscard]] RacePhase phase() const { return phase_; }
  /// False on the grid and under the lights: the AI holds its car (holdOnGrid()).
  [[nodiscard]] bool mayDrive() const { return phase_ != RacePhase::Grid && phase_ != RacePhase::Lights; }
  /// For an AI car: mayDrive() and its driver's reaction time since lights out has passed
  /// (settings' ai_reaction_*). A person's car needs no such rule: its driver reacts.
  [[nodiscard]] bool mayDrive(int car) const {
    return mayDrive() && now_s_ >= lights_out_s_ + reaction_s_[static_cast<std::size_t>(car)];
  }
  /// The AI driver of `car`'s reaction to the lights (s; 0 for a rolling start).
  [[nodiscard]] double reactionS(int car) const { return reaction_s_[static_cast<std::size_t>(car)]; }
  /// The red lights lit now (0..lights): 0 on the grid and once they are out.
  [[nodiscard]] int lightsLit() const { return lights_lit_; }
  /// The sim time the lights go out (s): known from the start, so tests can check the hold.
  [[nodiscard]] double lightsOutAtS() const { return lights_out_s_; }
  /// When the lights of a race under `settings` starting at `start_s` go out (s), before the
  /// race control exists: a car's lap timing (TrackProgress) can start there, so that lap 1 is
  /// timed from the start signal, not from the grid. `start_s` for a rolling start.
  [[nodiscard]] static double lightsOutAtS(const RaceControlSettings& settings, double start_s);

  [[nodiscard]] int cars() const { return static_cast<int>(standings_.size()); }
  [[nodiscard]] const CarStanding& standing(int car) const { return standings_[static_cast<std::size_t>(car)]; }
  /// Car indices in position order (P1 first).
  [[nodiscard]] const std::vector<int>& order() const { return order_; }
  [[nodiscard]] int jumpStarts() const;
  [[nodiscard]] const RaceControlSettings& settings() const { return settings_; }

  /// The results as they stand (final once phase() is CoolDown or Done).
  [[nodiscard]] RaceClassification classification() const;

  /// The input an AI car is held with while it may not drive: foot on the brake.
  [[nodiscard]] static DriverInput holdOnGrid() {
    DriverInput in;
    in.brake = 1.0f;
    return in;
  }
  /// A person's input while they may not drive yet (the grid, the lights): their foot stays on
  /// the brake until they press the throttle. A car left with no pedal on a sloped grid (Hill
  /// Circuit's) rolls back metres before the start and shows Wrong Way; a real driver holds it
  /// on the brake. The throttle is theirs, so a jump start still is too.
  [[nodiscard]] static DriverInput personOnGrid(DriverInput in) {
    if (in.throttle <= 0.0f) in.brake = 1.0f;
    return in;
  }

 private:
  struct Car {
    double distance_m = 0;      // Race distance now (m).
    double max_distance_m = 0;  // The farthest it has been (m): laps count on this.
    double grid_m = 0;          // Where it stood on the grid (m).
    double own_m = 0;           // Before the start: ground gained by itself, not while pushed (m).
    bool shoved = false;        // Pushed by another car and not yet at rest since.
    double last_lap_distance_m = 0;
    double progress_mark_m = 0;  // For retirement: new ground since progress_mark_s.
    double progress_mark_s = 0;
    std::optional<double> last_crossing_s;  // Sim time of its last crossing of the line.
    int fastest_lap_number = 0;
  };
  struct Crossing {
    double time_s;
    int car;
    int lap;  // Laps completed with this crossing.
  };

  void finishCar(int car, double time_s, int laps);
  void rankAndGap();

  RaceControlSettings settings_;
  double length_m_;
  std::vector<std::string> names_;
  std::vector<Car> cars_;
  std::vector<CarStanding> standings_;
  std::vector<int> order_;
  std::vector<double> reaction_s_;
  std::vector<bool> was_running_;    // This tick's, reused.
  TimingPoints timing_;
  RacePhase phase_ = RacePhase::Grid;
  int lights_lit_ = 0;
  double lights_on_s_ = 0;
  double lights_out_s_ = 0;
  double flag_s_ = 0;          // Sim time the chequered flag came out.
  double cooldown_from_s_ = 0;
  double now_s_ = 0;
  std::vector<Crossing> crossings_;  // This tick's, reused.
};

}  // namespace redline
