#pragma once
// The cars on a track as the game client drives them: the player's car and any AI opponents in
// one field (sim/race/race_field.h, the headless race's own loop), each car's place on the lap,
// and the last two snapshots of every car that the renderer interpolates between. The player's
// input or the AI driver steers the player's car, one fixed tick at a time; the opponents are
// the same AI driver as `redline drive`'s, and see the player's car as they see each other.
// Tuning changes go through Simulation::queueSettings and reach the car at the next tick.
//
// Every tick's input of every car is kept, so that a session can be saved as a replay
// (replay.h, session_replay.h): alone on the track a one-car race with a standing start, in a
// race the whole field under race control's rules, which `redline replay` re-simulates to the
// same state as long as the player's car was neither tuned nor reset by hand (replayable()).
// In a race the inputs are kept up to the tick race control is Done, and the state then, so that
// the replay ends where the race did. An AI car stuck for 4 s is put back on the road as in the
// headless races; the player's only when upset (stuck_watch.h), which the replay records
// (Replay::driven_by_person).

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/game/sector_clock.h"
#include "sim/ai/difficulty.h"
#include "sim/race/race_field.h"
#include "sim/race/stuck_hint.h"
#include "sim/track/track.h"
#include "ui/hud.h"

namespace redline {

/// Who is on the track besides the player.
struct SessionField {
  int opponents = 0;                 ///< AI cars, 0..23.
  /// The player's grid slot; −1: last, behind the opponents.
  int player_slot = -1;
  /// The opponents' AI settings, one each (difficulty.h); empty: the default AI.
  std::vector<AiDriverSettings> ai;
  /// The level `ai` was made at (opponents.h), which a replay of the race records.
  Difficulty difficulty = Difficulty::Pro;
  std::vector<std::string> names;    ///< The opponents' names, one each.
  bool rolling = false;              ///< Rolling start (the screenshots and benchmarks).
  /// Where set, a race to race control's rules (its laps and start are taken from here).
  std::optional<RaceControlSettings> race;
  /// The player's car is driven by a person (false under the autopilot): the sim does not put
  /// it back on the road for standing still (stuck_watch.h).
  bool player_is_person = true;
  /// Split screen (split_window.h): the names of the other people at the wheel, each with a car
  /// of their own in the slots just behind the player's (the player's slot moved up where they
  /// would not fit behind it). Empty: the player alone.
  std::vector<std::string> more_players;
};

class GameSession {
 public:
  /// `rolling`: start at the racing line's pace (the screenshots and benchmarks); otherwise a
  /// standing start on the grid. The player alone on the track.
  /// `player_is_person` as SessionField's.
  GameSession(const Track& track, const CarSettings& car, VehicleModel model, bool rolling,
              bool player_is_person = true);
  /// The player and `field.opponents` AI cars.
  GameSession(const Track& track, const CarSettings& car, VehicleModel model, const SessionField& field,
              const std::string& player_name);
  /// A field as the headless race would make it (race.h's fieldOptionsFor): a replay's, shown
  /// from car `player`'s seat. Its names are options.names, field_names.h's beyond them.
  GameSession(const Track& track, const CarSettings& car, const FieldOptions& options, std::size_t player);

  /// One tick; the AI drives the player's car when `player` is null. Under race control's
  /// lights every car the AI drives stands on its brakes; the player's own input is not held (a
  /// jump start is the player's to make). Returns the player's lap completed this tick, if
  /// any; every car's is in lapsThisTick().
  std::optional<LapRecord> tick(const DriverInput* player);
  /// One tick of a split-screen session: person k's input in `persons[k]` (null: the AI drives
  /// that car). Returns the seated player's lap, if any.
  std::optional<LapRecord> tick(std::span<const DriverInput* const> persons);
  /// The people at the wheel (1 but in split screen), and which of them "the player" means
  /// for everything below (the HUD, the records, resetCar, retirePlayer): each viewport and
  /// each player's records seat theirs before reading.
  [[nodiscard]] std::size_t seats() const { return persons_.size(); }
  void seat(std::size_t k) {
    seat_ = std::min(k, persons_.size() - 1);
    player_ = persons_[seat_];
  }
  [[nodiscard]] std::size_t seated() const { return seat_; }
  /// The car of person k.
  [[nodiscard]] std::size_t seatCar(std::size_t k) const { return persons_[k]; }
  /// One tick with every car's input given (a replay's), one per car.
  std::optional<LapRecord> tick(const std::vector<DriverInput>& inputs);
  /// Race control, in a race.
  [[nodiscard]] const RaceControl* race() const { return field_->control(); }
  /// Takes the player's car out of the race (quit before the flag).
  void retirePlayer() { field_->retire(player_); }
  /// The field's retirements due before the coming tick (a replay's: RaceField::retireDue).
  void retireDue() { field_->retireDue(); }
  /// The player's car's settings from the next tick on (the tuning panel's path).
  void applySettings(const CarSettings& settings);
  /// The player's car on a manual box from the next tick (an SCR client names its gear,
  /// play --driver scr); not a tuning change: the setup is the same.
  void useManualGearbox() {
    CarSettings manual = settings_;
    manual.gearbox.mode = ShiftMode::Manual;
    field_->queueSettings(player_, manual);
  }
  [[nodiscard]] const CarSettings& settings() const { return settings_; }
  /// The player's car back on the road at the nearest centerline point, at rest, facing the way
  /// of the lap.
  void resetCar();

  [[nodiscard]] const VehicleState& previous() const { return previous_[player_]; }
  [[nodiscard]] const VehicleState& current() const { return field_->state(player_); }
  [[nodiscard]] double timeS() const { return field_->sim().clock().seconds(); }
  [[nodiscard]] double tickS() const { return field_->sim().clock().dt(); }
  [[nodiscard]] std::int64_t ticks() const { return field_->sim().clock().count(); }
  [[nodiscard]] HudData hud(double fps) const;
  /// The chassis touched a wall or another car at the last tick (feedback jolts, collision sounds).
  [[nodiscard]] bool inContact() const { return field_->touchingWall(player_) || field_->touchingCar(player_); }
  [[nodiscard]] const TrackProgress& progress() const { return field_->progress(player_); }
  [[nodiscard]] double lapTimeS() const { return progress().currentLapTimeS(timeS()); }
  [[nodiscard]] std::uint64_t stateHash() const { return field_->sim().stateHash(); }

  // Every car: the player's is playerIndex().
  [[nodiscard]] std::size_t cars() const { return field_->cars(); }
  [[nodiscard]] std::size_t playerIndex() const { return player_; }
  [[nodiscard]] const VehicleState& carPrevious(std::size_t car) const { return previous_[car]; }
  [[nodiscard]] const VehicleState& carCurrent(std::size_t car) const { return field_->state(car); }
  [[nodiscard]] const std::string& carName(std::size_t car) const { return names_[car]; }
  /// The player's name once it is known (the name prompt answered after the grid was made).
  void setPlayerName(const std::string& name) {
    if (!name.empty()) names_[player_] = name;
  }
  [[nodiscard]] const RaceField& field() const { return *field_; }
  [[nodiscard]] const std::vector<std::optional<LapRecord>>& lapsThisTick() const { return *laps_; }
  /// Each car's input at the last tick.
  [[nodiscard]] const std::vector<DriverInput>& carInputs() const { return car_inputs_; }

  /// The player's input of every tick so far, in order.
  [[nodiscard]] const std::vector<DriverInput>& inputs() const { return seats_[seat_].inputs; }
  /// Whether a person drives the player's car (SessionField::player_is_person).
  [[nodiscard]] bool playerIsPerson() const { return player_is_person_; }
  /// The player's input of the last tick.
  [[nodiscard]] const DriverInput& lastInput() const { return car_inputs_[player_]; }
  /// The player's resets so far: by hand (resetCar) and when stuck or off the road.
  /// The lap's length along the centre line (m).
  [[nodiscard]] double lapLengthM() const { return track_->centerline.length(); }
  [[nodiscard]] int resets() const { return field_->result(player_).resets; }
  /// The player's wall contacts so far (counted on contact, as the headless races count them).
  [[nodiscard]] int wallHits() const { return field_->result(player_).wall_hits; }
  /// Why the player's car was last put back on the road ("car reset", "left the track",
  /// "stuck, car reset") and when (s); empty before the first time.
  [[nodiscard]] const std::string& lastResetReason() const { return seats_[seat_].reset_reason; }
  [[nodiscard]] double lastResetS() const { return seats_[seat_].reset_s; }
  /// Every car's sector times as driven.
  [[nodiscard]] const SectorClock& sectors() const { return *sectors_; }
  /// The car was tuned since the start (its laps are on a modified setup).
  [[nodiscard]] bool tuned() const { return tuned_; }
  /// The inputs re-create this session: no tuning and no reset by hand, neither of which is
  /// an input.
  [[nodiscard]] bool replayable() const { return !tuned_ && manual_resets_ == 0; }
  /// Every car's input of every tick, tick-major (inputs[tick * cars + car]); in a race, up to
  /// the tick race control was Done.
  [[nodiscard]] const std::vector<DriverInput>& fieldInputs() const { return field_inputs_; }
  /// The field as it was made (its rules, start, who drives which car, the AI).
  [[nodiscard]] const FieldOptions& fieldOptions() const { return options_; }
  /// Each car's AI level (SessionField::difficulty for the opponents; pro for the player's).
  [[nodiscard]] const std::vector<Difficulty>& aiLevels() const { return ai_levels_; }
  /// Race control was Done at the last tick fieldInputs() holds; the state hash and every
  /// car's counted laps then.
  [[nodiscard]] bool raceDone() const { return done_.has_value(); }
  [[nodiscard]] std::uint64_t doneStateHash() const { return done_ ? done_->state_hash : stateHash(); }
  [[nodiscard]] const std::vector<CarRaceResult>& doneResults() const { return done_->results; }

 private:
  void start(const CarSettings& car, VehicleModel model, const SessionField& field);
  void build(const CarSettings& car);
  /// The step after every car's input is set; `player`: the person's input, for the stuck hint.
  std::optional<LapRecord> stepField(std::span<const DriverInput* const> persons);
  /// What is kept for each person at the wheel (seat()).
  struct Seat {
    StuckHint stuck_hint;  ///< "Backspace: back on the road".
    std::vector<DriverInput> inputs;  ///< Their car's input of every tick.
    std::string reset_reason;
    double reset_s = -1;
  };
  struct Done {
    std::uint64_t state_hash = 0;
    std::vector<CarRaceResult> results;
  };
  /// The player's slot (the first person's: the others follow it).
  static std::size_t slotOf(const SessionField& field, int cars);

  const Track* track_;
  CarSettings settings_;
  FieldOptions options_;
  std::vector<Difficulty> ai_levels_;
  std::unique_ptr<RaceField> field_;
  bool player_is_person_ = true;  ///< SessionField's, kept for the session's replay.
  std::size_t player_ = 0;  ///< The seated person's car.
  std::vector<std::size_t> persons_{0};  ///< Each person's car.
  std::vector<Seat> seats_{1};
  std::size_t seat_ = 0;
  std::vector<std::string> names_;
  std::vector<VehicleState> previous_;
  std::vector<DriverInput> car_inputs_;
  const std::vector<std::optional<LapRecord>>* laps_ = nullptr;
  std::vector<DriverInput> field_inputs_;
  std::optional<Done> done_;
  std::unique_ptr<SectorClock> sectors_;
  int manual_resets_ = 0;  ///< Everyone's.
  bool tuned_ = false;
};

}  // namespace redline
