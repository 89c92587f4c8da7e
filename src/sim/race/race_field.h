#pragma once
// A field of cars on a track, one tick at a time: the simulation, each car's place on the lap,
// its AI driver, and the rules every race applies after each step (back on the road when over a
// wall or stuck, laps, wall and car contacts). The headless race (race.h) and the game's session
// (app/game/game_session.h) both run their cars through this, so that a car in the game window
// and the same car in `redline drive` see the same rules in the same order.
//
// A tick: observe() (every car as the others see it) → each car's input (aiInput(i), or the
// player's, or a replay's) → step(inputs).

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "sim/ai/ai_driver.h"
#include "sim/ai/racing_line.h"
#include "sim/driver_input.h"
#include "sim/race/race.h"
#include "sim/race/race_control.h"
#include "sim/race/stuck_watch.h"
#include "sim/simulation.h"
#include "sim/tick_phase_timer.h"
#include "sim/track/track.h"
#include "sim/track/track_progress.h"

namespace redline {

struct FieldOptions {
  int cars = 1;
  VehicleModel model = VehicleModel::Sim;
  int tick_hz = 240;
  /// Off the grid at the racing line's pace, with flying laps; otherwise at rest, lap 1 timed
  /// from the start.
  bool rolling_start = true;
  /// A car's laps stop counting after this many (it has finished); 0: never.
  int laps = 0;
  /// The AI's settings, adjusted for the classic model by the field (as runRace always did).
  AiDriverSettings ai;
  /// Where not empty, car i's AI plans with ai_per_car[i] instead (difficulty per car); each
  /// still adjusted for the model, with a racing line and speed profile of its own.
  std::vector<AiDriverSettings> ai_per_car;
  /// Where set, the field is run to race control's rules (race_control.h): lap 1 timed from
  /// lights out, the AI held on its brakes until then, no stuck reset on the grid, and
  /// control() judging positions, flags and the finish. Its `laps` and `standing_start` are
  /// taken from `laps` and `rolling_start`.
  std::optional<RaceControlSettings> race_control;
  std::vector<std::string> names;  ///< The drivers' names for race control.
  /// Where true, car i is driven by a person (the game's player, or a replay of one): it is
  /// put back on the road only when on its side, never for standing still (stuck_watch.h).
  std::vector<bool> driven_by_person;
  /// Where car i's entry is ≥ 0, race control retires it before that tick's step: the tick a
  /// game took the car out (retire(), a player who quit), fed back by a replay so that its
  /// re-simulation classifies the car as the game did.
  std::vector<std::int64_t> retire_at_tick;
};

class RaceField {
 public:
  RaceField(const Track& track, const CarSettings& car, const FieldOptions& options);
  RaceField(const RaceField&) = delete;
  RaceField& operator=(const RaceField&) = delete;

  /// Every car's place on the road as the others see it; once a tick, before aiInput().
  void observe();
  /// Car i's AI driver's input for this tick, seeing every other car (observe() first); on
  /// the grid and under race control's lights, foot on the brake.
  DriverInput aiInput(std::size_t car);
  /// Steps the world with every car's input, then applies the race's rules. Returns, per car,
  /// the lap it completed this tick (counted until it has `laps`). `on_lap` sees each at once.
  const std::vector<std::optional<LapRecord>>& step(const std::vector<DriverInput>& inputs,
                                                    TickPhaseTimer* timer = nullptr);
  std::function<void(int car, const LapRecord& lap, const CarRaceResult& so_far)> on_lap;

  /// Puts car i back on the road at its nearest centerline point, facing the lap's way (by hand).
  void resetCar(std::size_t car);
  /// The settings of car i from the next tick on.
  void queueSettings(std::size_t car, const CarSettings& settings) { sim_.queueSettings(static_cast<int>(car), settings); }

  [[nodiscard]] std::size_t cars() const { return entrants_.size(); }
  [[nodiscard]] const VehicleState& state(std::size_t car) const { return sim_.vehicle(static_cast<int>(car)).state(); }
  [[nodiscard]] const TrackProgress& progress(std::size_t car) const { return *entrants_[car].progress; }
  [[nodiscard]] const CarRaceResult& result(std::size_t car) const { return entrants_[car].result; }
  [[nodiscard]] bool touchingWall(std::size_t car) const { return entrants_[car].touching_wall; }
  [[nodiscard]] bool touchingCar(std::size_t car) const { return entrants_[car].touching_car; }
  [[nodiscard]] bool allFinished() const;
  /// Race control, where the field is run to its rules.
  [[nodiscard]] const RaceControl* control() const { return control_ ? &*control_ : nullptr; }
  /// Takes car i out of the race now, between two ticks (the player quit); race control only.
  /// A running car's retirement is noted with the tick it came before (retireTicks()).
  void retire(std::size_t car);
  /// Retires the cars FieldOptions::retire_at_tick names for the coming tick. step() does it
  /// first; a replay whose inputs end on that tick (the player quit, and the game stopped
  /// there) calls it itself, since no step follows.
  void retireDue();
  /// Per car, the tick before which retire() took it out; −1 for one it never took out.
  [[nodiscard]] const std::vector<std::int64_t>& retireTicks() const { return retire_ticks_; }
  /// The race is over: race control says Done, or without it every car has its laps.
  [[nodiscard]] bool over() const { return control_ ? control_->phase() == RacePhase::Done : allFinished(); }
  [[nodiscard]] const Simulation& sim() const { return sim_; }
  [[nodiscard]] const Track& track() const { return *track_; }
  [[nodiscard]] const FieldOptions& options() const { return options_; }
  /// The field's racing line (the AI settings' own, FieldOptions::ai), with its speed profile.
  [[nodiscard]] const RacingLine& line() const { return line_; }
  /// The final tallies: best laps, distances and wrong-way events filled in.
  [[nodiscard]] std::vector<CarRaceResult> results() const;

 private:
  struct Entrant {
    std::unique_ptr<TrackProgress> progress;
    std::unique_ptr<AiDriver> driver;
    CarRaceResult result;
    StuckWatch stuck;  ///< Puts the car back on the road when stuck (the AI's) or upset.
    bool touching_wall = false;
    bool touching_car = false;
  };
  /// A racing line planned for other AI settings than the field's.
  struct OwnLine {
    double grip_margin = 0, edge_margin_m = 0;
    std::unique_ptr<RacingLine> line;
  };
  [[nodiscard]] int carIndexOf(const btCollisionObject* body) const;
  [[nodiscard]] const RacingLine& lineFor(const AiDriverSettings& ai) const;
  void putBack(std::size_t car);

  const Track* track_;
  FieldOptions options_;
  Simulation sim_;
  const btRigidBody* walls_;
  RacingLine line_;
  std::vector<OwnLine> lines_;
  std::vector<Entrant> entrants_;
  std::vector<TrafficCar> field_, traffic_;
  std::vector<bool> touching_cars_;
  std::vector<std::int64_t> retire_ticks_;  ///< retireTicks().
  std::vector<std::optional<LapRecord>> laps_;
  std::optional<RaceControl> control_;
  std::vector<RaceCarSample> samples_;
  std::vector<DriverInput> held_inputs_;  // This tick's inputs with the people's on the grid held (personOnGrid).
};

}  // namespace redline
