#include "app/game/game_session.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "sim/race/field_names.h"

namespace redline {

GameSession::GameSession(const Track& track, const CarSettings& car, VehicleModel model, bool rolling,
                         bool player_is_person)
    : track_(&track), settings_(car) {
  SessionField alone;
  alone.rolling = rolling;
  alone.player_is_person = player_is_person;
  start(car, model, alone);
  names_ = {"You"};
}

GameSession::GameSession(const Track& track, const CarSettings& car, VehicleModel model, const SessionField& field,
                         const std::string& player_name)
    : track_(&track), settings_(car) {
  // Names first: race control takes them at the start.
  const int more = static_cast<int>(field.more_players.size());
  const int cars = 1 + more + std::max(0, field.opponents);
  const std::size_t player = slotOf(field, cars);
  std::size_t next = 0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(cars); ++i) {
    if (i == player) {
      names_.push_back(player_name.empty() ? "You" : player_name);
    } else if (i > player && i <= player + static_cast<std::size_t>(more)) {
      names_.push_back(field.more_players[i - player - 1]);
    } else {
      names_.push_back(next < field.names.size() ? field.names[next] : fieldName(static_cast<int>(i)));
      ++next;
    }
  }
  start(car, model, field);
}

std::size_t GameSession::slotOf(const SessionField& field, int cars) {
  // The others at the wheel (split screen) take the slots after the player's.
  const int last = cars - 1 - static_cast<int>(field.more_players.size());
  return field.player_slot < 0 || field.player_slot > last ? static_cast<std::size_t>(last)
                                                           : static_cast<std::size_t>(field.player_slot);
}

GameSession::GameSession(const Track& track, const CarSettings& car, const FieldOptions& options, std::size_t player)
    : track_(&track), settings_(car) {
  options_ = options;
  player_ = std::min(player, static_cast<std::size_t>(std::max(0, options.cars - 1)));
  persons_ = {player_};
  player_is_person_ = player_ < options.driven_by_person.size() && options.driven_by_person[player_];
  for (int i = 0; i < options.cars; ++i) {
    const auto k = static_cast<std::size_t>(i);
    names_.push_back(k < options.names.size() ? options.names[k] : fieldName(i));
  }
  ai_levels_.assign(static_cast<std::size_t>(options.cars), Difficulty::Pro);
  build(car);
}

void GameSession::start(const CarSettings& car, VehicleModel model, const SessionField& field) {
  FieldOptions& o = options_;
  o.cars = 1 + static_cast<int>(field.more_players.size()) + std::max(0, field.opponents);
  o.model = model;
  o.rolling_start = field.rolling;
  player_ = slotOf(field, o.cars);
  persons_.clear();
  for (std::size_t k = 0; k <= field.more_players.size(); ++k) persons_.push_back(player_ + k);
  seats_.assign(persons_.size(), Seat{});
  seat_ = 0;
  o.race_control = field.race;
  o.laps = field.race ? field.race->laps : 0;  // One number: race control's rules.
  o.names = names_;
  o.driven_by_person.assign(static_cast<std::size_t>(o.cars), false);
  for (const std::size_t person : persons_) o.driven_by_person[person] = field.player_is_person;
  player_is_person_ = field.player_is_person;
  ai_levels_.assign(static_cast<std::size_t>(o.cars), Difficulty::Pro);
  // The opponents' AI settings in grid order around the player's slot; the player's car keeps
  // the default AI (the autopilot).
  if (!field.ai.empty()) {
    std::size_t next = 0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(o.cars); ++i) {
      if (std::find(persons_.begin(), persons_.end(), i) != persons_.end()) {
        o.ai_per_car.push_back(o.ai);
      } else {
        o.ai_per_car.push_back(next < field.ai.size() ? field.ai[next] : o.ai);
        if (next < field.ai.size()) ai_levels_[i] = field.difficulty;
        ++next;
      }
    }
  }
  build(car);
}

void GameSession::build(const CarSettings& car) {
  field_ = std::make_unique<RaceField>(*track_, car, options_);
  previous_.resize(cars());
  for (std::size_t i = 0; i < cars(); ++i) previous_[i] = field_->state(i);
  car_inputs_.resize(cars());
  sectors_ = std::make_unique<SectorClock>(static_cast<int>(cars()), track_->sectors);
  static const std::vector<std::optional<LapRecord>> kNone;
  laps_ = &kNone;
}

std::optional<LapRecord> GameSession::tick(const DriverInput* player) {
  const DriverInput* const one[] = {player};
  return tick(std::span<const DriverInput* const>(one, persons_.size() == 1 ? 1 : 0));
}

std::optional<LapRecord> GameSession::tick(std::span<const DriverInput* const> persons) {
  for (std::size_t i = 0; i < cars(); ++i) previous_[i] = field_->state(i);
  field_->observe();
  for (std::size_t i = 0; i < cars(); ++i) {
    // A person's car asks no AI for an input (its driver's state stays as it was).
    const auto seat = static_cast<std::size_t>(std::find(persons_.begin(), persons_.end(), i) - persons_.begin());
    const DriverInput* person = seat < persons.size() ? persons[seat] : nullptr;
    car_inputs_[i] = person != nullptr ? *person : field_->aiInput(i);
  }
  return stepField(persons);
}

std::optional<LapRecord> GameSession::tick(const std::vector<DriverInput>& inputs) {
  for (std::size_t i = 0; i < cars(); ++i) previous_[i] = field_->state(i);
  field_->observe();  // As runRace does on every tick, replaying or not.
  for (std::size_t i = 0; i < cars(); ++i) car_inputs_[i] = i < inputs.size() ? inputs[i] : DriverInput{};
  return stepField({});
}

std::optional<LapRecord> GameSession::stepField(std::span<const DriverInput* const> persons) {
  for (std::size_t k = 0; k < persons_.size(); ++k) seats_[k].inputs.push_back(car_inputs_[persons_[k]]);
  // After race control is Done the race is over: its replay ends there (the cool-down's last
  // frames until the results are the window's, not the race's).
  if (!done_) field_inputs_.insert(field_inputs_.end(), car_inputs_.begin(), car_inputs_.end());
  // Only the two counters are needed: a copy of the result would copy every lap, each tick.
  constexpr std::size_t kMaxSeats = 4;
  std::array<int, kMaxSeats> resets_before{}, off_road_before{};
  const std::size_t seats = std::min(persons_.size(), kMaxSeats);
  for (std::size_t k = 0; k < seats; ++k) {
    resets_before[k] = field_->result(persons_[k]).resets;
    off_road_before[k] = field_->result(persons_[k]).off_road_resets;
  }
  laps_ = &field_->step(car_inputs_);
  for (std::size_t k = 0; k < seats; ++k) {
    Seat& seat = seats_[k];
    const std::size_t car = persons_[k];
    const CarRaceResult& after = field_->result(car);
    if (k < persons.size() && persons[k] != nullptr) seat.stuck_hint.update(*persons[k], field_->state(car), tickS());
    if (after.off_road_resets > off_road_before[k]) {
      seat.reset_reason = "left the track";
      seat.reset_s = timeS();
      seat.stuck_hint.reset();
    } else if (after.resets > resets_before[k]) {
      seat.reset_reason = "stuck, car reset";
      seat.reset_s = timeS();
      seat.stuck_hint.reset();
    }
  }
  for (std::size_t i = 0; i < cars(); ++i) sectors_->update(i, field_->progress(i), timeS(), (*laps_)[i]);
  if (!done_ && race() != nullptr && race()->phase() == RacePhase::Done) done_ = Done{stateHash(), field_->results()};
  return (*laps_)[player_];
}

void GameSession::applySettings(const CarSettings& settings) {
  settings_ = settings;
  field_->queueSettings(player_, settings);
  tuned_ = true;
}

void GameSession::resetCar() {
  field_->resetCar(player_);
  Seat& seat = seats_[seat_];
  seat.stuck_hint.reset();
  previous_[player_] = current();
  ++manual_resets_;
  seat.reset_reason = "car reset";
  seat.reset_s = timeS();
}

HudData GameSession::hud(double fps) const {
  const VehicleState& s = current();
  const TrackProgress& p = progress();
  HudData h;
  h.distance_m = p.distanceTravelledM();
  h.lap_distance_m = p.lapDistanceM();
  h.lap_length_m = lapLengthM();
  h.lap = p.lapsCompleted() + 1;
  h.speed_kmh = std::abs(s.forward_speed_mps) * 3.6;
  h.best_lap_s = p.bestLapS();
  h.lap_time_s = p.currentLapTimeS(timeS());
  h.rpm = s.engine_rpm;
  h.redline_rpm = settings_.engine.limiter_rpm;
  h.gear = s.gear;
  h.fps = fps;
  h.wrong_way = p.wrongWay();
  h.stuck_hint = seats_[seat_].stuck_hint.showing();
  h.sectors = sectors_->marked(player_);
  return h;
}

}  // namespace redline
