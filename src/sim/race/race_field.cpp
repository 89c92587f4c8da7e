#include "sim/race/race_field.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "sim/ai/speed_profile.h"
#include "sim/race/track_limits.h"

namespace redline {

namespace {

// The share of the classic model's step-friction grip the AI plans with (-).
constexpr double kClassicGripMargin = 0.75;
constexpr double kClassicCrossTrackGain = 3.0;  // k of the Stanley controller (1/s).
constexpr double kClassicPassMaxCurvature = 1.0 / 400;  // Bends it may pass in (1/m).
constexpr double kClassicShiftRateMps = 1.5;  // Across the road to pass, gently (m/s).
constexpr double kClassicAnticipationS = 0.3;  // Brakes for the speed this far ahead (s).
// A rolling start is no faster than this (m/s).
constexpr double kRollingStartMaxMps = 30;

// The AI's settings for `model`: the classic model's car has no slip angles and a rear friction
// that steps down when it slides, so its AI plans with less grip and passes only on straights.
AiDriverSettings aiSettingsForModel(VehicleModel model, AiDriverSettings ai) {
  // The classic model's tires have no slip angle (Bullet stops lateral sliding outright until
  // they skid), so its car needs no extra lock for understeer.
  // Its rear friction steps down above drop_above_g, so the AI keeps well under it; and with no
  // slip angles to ease it the car answers the wheel at once, so the AI can hold the line tighter.
  if (model == VehicleModel::Classic) {
    ai.understeer_rad_per_g = 0;
    // A difficulty below pro (difficulty.h) plans with that share of this margin; none above it.
    ai.grip_margin = kClassicGripMargin * std::min(1.0, ai.grip_margin / AiDriverSettings{}.grip_margin);
    ai.cross_track_gain = kClassicCrossTrackGain;
    // Its rear friction steps down when the car slides, so it passes only on near-straights.
    ai.pass_max_curvature_per_m = kClassicPassMaxCurvature;
    ai.shift_rate_mps = kClassicShiftRateMps;
    // Its pedals as they were measured with (the rollover soak, the hashes): the speed error
    // alone, braking for the profile 0.3 s ahead (or earlier, at a lower difficulty).
    ai.feed_forward_pedals = false;
    ai.chooses_gear = false;  // Its box keeps the report's automatic rules.
    ai.anticipation_s = std::max(ai.anticipation_s, kClassicAnticipationS);
  }
  return ai;
}

// The field's line (ai_driver_settings.h's minimum_curvature_line, the field's own setting for
// every car): the minimum-curvature line, or the shortest path the AI is measured to hold.
RacingLine planLine(const Centerline& c, double margin_m, const AiDriverSettings& field) {
  return field.minimum_curvature_line ? computeRacingLine(c, margin_m) : shortestPathLine(c, margin_m);
}

}  // namespace

RaceField::RaceField(const Track& track, const CarSettings& car, const FieldOptions& field_options)
    : track_(&track), options_(field_options), sim_(field_options.tick_hz), walls_(&addTrackToWorld(sim_.world(), track)) {
  options_.ai = aiSettingsForModel(options_.model, options_.ai);
  for (AiDriverSettings& ai : options_.ai_per_car) ai = aiSettingsForModel(options_.model, ai);
  line_ = planLine(track.centerline, options_.ai.edge_margin_m, options_.ai);
  fillSpeedProfile(line_, carLimits(car, options_.model, options_.ai.grip_margin));
  // A car whose AI plans with another share of the grip or keeps another distance from the
  // walls drives its own line and speed profile; cars alike share one.
  for (const AiDriverSettings& ai : options_.ai_per_car) {
    const bool same = ai.grip_margin == options_.ai.grip_margin && ai.edge_margin_m == options_.ai.edge_margin_m;
    const bool known = same || std::any_of(lines_.begin(), lines_.end(), [&](const OwnLine& l) {
                         return l.grip_margin == ai.grip_margin && l.edge_margin_m == ai.edge_margin_m;
                       });
    if (known) continue;
    // The line's geometry depends on the wall margin alone; the grip share changes only its
    // speeds. So a line already planned with this margin is copied (its 1500 relaxation sweeps
    // not run again) and given this car's speed profile, which overwrites every speed.
    const RacingLine* same_path = ai.edge_margin_m == options_.ai.edge_margin_m ? &line_ : nullptr;
    for (const OwnLine& l : lines_) {
      if (!same_path && l.edge_margin_m == ai.edge_margin_m) same_path = l.line.get();
    }
    OwnLine& own = lines_.emplace_back();
    own.grip_margin = ai.grip_margin;
    own.edge_margin_m = ai.edge_margin_m;
    own.line = std::make_unique<RacingLine>(same_path ? *same_path : planLine(track.centerline, ai.edge_margin_m, options_.ai));
    fillSpeedProfile(*own.line, carLimits(car, options_.model, ai.grip_margin));
  }

  ProgressSettings progress_settings;
  progress_settings.sectors = track.sectors;
  progress_settings.flying_start = options_.rolling_start;
  // Under race control's lights, lap 1 is timed from lights out, not from the grid.
  std::optional<RaceControlSettings> rules = options_.race_control;
  if (rules) {
    rules->laps = options_.laps;
    rules->standing_start = !options_.rolling_start;
  }
  const double timing_from_s = rules ? RaceControl::lightsOutAtS(*rules, 0.0) : 0.0;
  entrants_.resize(static_cast<std::size_t>(options_.cars));
  retire_ticks_.assign(entrants_.size(), -1);
  // The sim model's cars drive the shift map (Gearbox::shiftMapRules), as the game's player's
  // car does: at full pedal it holds the gear with the most force at the wheels, the one the
  // speed profile plans with (speed_profile.h). The report's rules never come down a gear for a
  // corner: out of a bend the car pulled in 5th at 4500 rpm, 2/3 of its power, 20-35 km/h under
  // its plan on every exit of Greeble City. The classic model always keeps the report's rules.
  CarSettings driven = car;
  if (options_.model == VehicleModel::Sim) driven.gearbox.shift_map = true;
  for (int i = 0; i < options_.cars; ++i) {
    const Pose pose = track.gridPose(i);
    const auto k = static_cast<std::size_t>(i);
    const bool person = k < options_.driven_by_person.size() && options_.driven_by_person[k];
    const AiDriverSettings& ai = k < options_.ai_per_car.size() ? options_.ai_per_car[k] : options_.ai;
    // An AI that picks its own gear (gear_choice.h) drives a manual box, as a player on the paddles.
    CarSettings own = driven;
    if (!person && ai.chooses_gear) own.gearbox.mode = ShiftMode::Manual;
    sim_.addVehicle(options_.model, own, pose);
    if (options_.rolling_start) {
      // Off the grid at a pace the corner ahead allows, as after a formation lap.
      const int at = track.centerline.nearest(pose.ground);
      sim_.vehicle(i).setForwardSpeed(std::min(kRollingStartMaxMps, 0.8 * line_.speed_mps[static_cast<std::size_t>(at)]));
    }
    Entrant& e = entrants_[static_cast<std::size_t>(i)];
    e.progress = std::make_unique<TrackProgress>(track.centerline, progress_settings, sim_.vehicle(i).state().position,
                                                 timing_from_s);
    e.driver = std::make_unique<AiDriver>(track.centerline, lineFor(ai), car, ai);
    e.stuck = StuckWatch(person);
  }
  laps_.resize(entrants_.size());
  samples_.resize(entrants_.size());
  // Race control watches the field from where it stands on the grid.
  if (rules) {
    std::vector<double> grid_m;
    for (const Entrant& e : entrants_) grid_m.push_back(e.progress->lapDistanceM());
    control_.emplace(*rules, track.centerline.length(), options_.names, grid_m, 0.0);
  }
}

const RacingLine& RaceField::lineFor(const AiDriverSettings& ai) const {
  for (const OwnLine& l : lines_) {
    if (l.grip_margin == ai.grip_margin && l.edge_margin_m == ai.edge_margin_m) return *l.line;
  }
  return line_;
}

int RaceField::carIndexOf(const btCollisionObject* body) const {
  for (std::size_t j = 0; j < entrants_.size(); ++j) {
    if (&sim_.vehicle(static_cast<int>(j)).chassisBody() == body) return static_cast<int>(j);
  }
  return -1;
}

void RaceField::observe() {
  field_.clear();
  for (std::size_t j = 0; j < entrants_.size(); ++j) {
    const VehicleState& o = state(j);
    field_.push_back({entrants_[j].progress->lapDistanceM(),
                      track_->centerline.lateralOffset(entrants_[j].progress->index(), o.position), o.forward_speed_mps});
  }
}

DriverInput RaceField::aiInput(std::size_t i) {
  // On the grid, under the lights, and for the driver's reaction after they go out.
  if (control_ && !control_->mayDrive(static_cast<int>(i))) return RaceControl::holdOnGrid();
  // Every other car, the player's included: the AI gives way to a person as to another AI.
  traffic_.assign(field_.begin(), field_.begin() + static_cast<std::ptrdiff_t>(i));
  traffic_.insert(traffic_.end(), field_.begin() + static_cast<std::ptrdiff_t>(i) + 1, field_.end());
  const Entrant& e = entrants_[i];
  return e.driver->drive(state(i), e.progress->index(), e.progress->lapDistanceM(), traffic_, sim_.clock().dt());
}

void RaceField::putBack(std::size_t i) {
  const Entrant& e = entrants_[i];
  // Set down rolled with the road (Track::roadPose): put down level on a banked road, a car
  // lands on its outer wheels and is thrown over (wip-handling's banked-spawn finding).
  sim_.vehicle(static_cast<int>(i)).resetTo(track_->roadPose(e.progress->index()));
  e.driver->rejoin();
}

void RaceField::resetCar(std::size_t i) {
  putBack(i);
  ++entrants_[i].result.resets;
}

void RaceField::retireDue() {
  // A replay's retirements, where the game made them: between the previous tick and this one.
  for (std::size_t i = 0; i < options_.retire_at_tick.size() && i < entrants_.size(); ++i) {
    if (options_.retire_at_tick[i] == sim_.clock().count()) retire(i);
  }
}

void RaceField::retire(std::size_t car) {
  if (!control_ || control_->standing(static_cast<int>(car)).status != CarRaceStatus::Running) return;
  control_->retire(static_cast<int>(car));
  retire_ticks_[car] = sim_.clock().count();
}

const std::vector<std::optional<LapRecord>>& RaceField::step(const std::vector<DriverInput>& inputs,
                                                             TickPhaseTimer* timer) {
  retireDue();
  sim_.step(inputs, timer);
  if (timer) timer->enter(TickPhase::Track);
  const double now = sim_.clock().seconds();
  const double dt = sim_.clock().dt();
  // Car-to-car contacts: a pair of chassis in touch this tick. Counted per car on onset.
  touching_cars_.assign(entrants_.size(), false);
  for (const auto& [a, b] : sim_.world().touchingPairs()) {
    const int ia = carIndexOf(a), ib = carIndexOf(b);
    if (ia >= 0 && ib >= 0) touching_cars_[static_cast<std::size_t>(ia)] = touching_cars_[static_cast<std::size_t>(ib)] = true;
  }
  for (std::size_t i = 0; i < entrants_.size(); ++i) {
    Entrant& e = entrants_[i];
    laps_[i].reset();
    Vehicle& v = sim_.vehicle(static_cast<int>(i));
    const VehicleState& s = v.state();
    // Outside the walls: back on the road, before this tick's progress, so that a line crossed
    // out there does not count, and the lap in progress does not either.
    if (TrackLimits::outside(track_->centerline, e.progress->index(), s.position, track_->wall_height_m,
                             track_->runoff_m)) {
      putBack(i);
      e.progress->voidLap();
      ++e.result.resets;
      ++e.result.off_road_resets;
    }
    std::optional<LapRecord> lap = e.progress->update(s.position, s.velocity, now, dt);
    samples_[i] = {e.progress->lapDistanceM(), lap ? std::optional<double>(lap->time_s) : std::nullopt, touching_cars_[i]};
    if (lap && !e.result.finished) {
      e.result.laps.push_back(*lap);
      if (options_.laps > 0 && static_cast<int>(e.result.laps.size()) >= options_.laps) e.result.finished = true;
      laps_[i] = *lap;
      if (on_lap) on_lap(static_cast<int>(i), *lap, e.result);
    }
    e.result.max_speed_kmh = std::max(e.result.max_speed_kmh, units::mpsToKmh(groundSpeedMps(s)));
    const bool on_wall = sim_.world().touchesWall(v.chassisBody(), *walls_);
    if (on_wall && !e.touching_wall) ++e.result.wall_hits;
    e.touching_wall = on_wall;
    if (touching_cars_[i] && !e.touching_car) ++e.result.car_contacts;
    e.touching_car = touching_cars_[i];
    // Stuck against something, going the wrong way, or upset: back onto the road where it is,
    // facing the right way. Standing still on the grid is not being stuck.
    if ((!control_ || control_->mayDrive()) && e.stuck.update(s, e.progress->wrongWay(), now, dt)) {
      putBack(i);
      ++e.result.resets;
    }
  }
  if (control_) control_->update(now, samples_);
  return laps_;
}

bool RaceField::allFinished() const {
  return std::all_of(entrants_.begin(), entrants_.end(), [](const Entrant& e) { return e.result.finished; });
}

std::vector<CarRaceResult> RaceField::results() const {
  std::vector<CarRaceResult> out;
  for (const Entrant& e : entrants_) {
    CarRaceResult r = e.result;
    for (const LapRecord& lap : r.laps) r.best_lap_s = std::min(r.best_lap_s.value_or(lap.time_s), lap.time_s);
    r.distance_m = e.progress->distanceTravelledM();
    r.wrong_way_events = e.progress->wrongWayEvents();
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace redline
