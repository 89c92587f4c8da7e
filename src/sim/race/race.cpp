#include "sim/race/race.h"

#include "core/units.h"
#include "sim/race/race_field.h"

namespace redline {

namespace {
// The race gives up after this many seconds per lap (s).
constexpr double kMaxSecondsPerLap = 600;
}  // namespace

FieldOptions fieldOptionsFor(const RaceOptions& options) {
  FieldOptions field_options;
  field_options.cars = options.cars;
  field_options.model = options.model;
  field_options.tick_hz = options.tick_hz;
  field_options.rolling_start = options.rolling_start;
  field_options.laps = options.laps;
  field_options.ai = options.ai;
  field_options.ai_per_car = options.ai_per_car;
  field_options.race_control = options.race_control;
  field_options.names = options.names;
  field_options.driven_by_person = options.driven_by_person;
  field_options.retire_at_tick = options.retire_at_tick;
  return field_options;
}

RaceResult runRace(const Track& track, const CarSettings& car, const RaceOptions& options) {
  TickPhaseTimer* const timer = options.phase_timer;
  auto phase = [timer](TickPhase p) {
    if (timer) timer->enter(p);
  };
  phase(TickPhase::Setup);
  RaceField field(track, car, fieldOptionsFor(options));
  field.on_lap = options.on_lap;

  std::vector<DriverInput> inputs(field.cars());
  std::vector<TelemetrySample> telemetry;
  const double give_up_s = kMaxSecondsPerLap * options.laps;
  bool inputs_ran_out = false;
  while (field.sim().clock().seconds() < give_up_s) {
    const std::int64_t tick = field.sim().clock().count();
    if (options.max_ticks > 0 && tick >= options.max_ticks) break;
    phase(TickPhase::Ai);
    // Every car as the others see it, once per tick; each driver gets all but itself.
    field.observe();
    // A replay's inputs stand in for the AI drivers' (whose own state never reaches the physics).
    const bool replaying = static_cast<bool>(options.input_source);
    if (replaying && !options.input_source(tick, inputs)) {
      field.retireDue();  // A player who quit on the last recorded tick is out all the same.
      inputs_ran_out = true;
      break;
    }
    for (std::size_t i = 0; !replaying && i < field.cars(); ++i) inputs[i] = field.aiInput(i);
    if (options.on_inputs) options.on_inputs(tick, inputs);
    field.step(inputs, timer);
    const double now = field.sim().clock().seconds();
    if (options.on_first_car) options.on_first_car(now, field.state(0), field.touchingWall(0) || field.touchingCar(0));
    if (options.telemetry_every_ticks > 0 && field.sim().clock().count() % options.telemetry_every_ticks == 0) {
      const std::size_t who = static_cast<std::size_t>(options.telemetry_car);
      const VehicleState& s = field.state(who);
      const TrackProgress& p = field.progress(who);
      const DriverInput& in = inputs[who];
      telemetry.push_back({now, p.lapsCompleted() + 1, p.distanceTravelledM(), p.lapDistanceM(),
                           units::mpsToKmh(groundSpeedMps(s)), s.engine_rpm, s.gear, in.throttle,
                           in.brake, in.steer, s.lateral_accel_g, s.longitudinal_accel_g,
                           s.position.x, s.position.y, s.position.z, p.wrongWay()});
      const auto here = static_cast<std::size_t>(track.centerline.wrap(p.index()));
      telemetry.back().offset_m = track.centerline.lateralOffset(p.index(), s.position);
      telemetry.back().line_offset_m = field.line().offset_m[here];
      telemetry.back().plan_kmh = units::mpsToKmh(field.line().speed_mps[here]);
      telemetry.back().half_width_m = track.centerline[p.index()].half_width_m;
      telemetry.back().touching_wall = field.touchingWall(who);
    }
    if (field.over()) break;
  }
  phase(TickPhase::Done);

  RaceResult result;
  result.track = track.name;
  result.sim_seconds = field.sim().clock().seconds();
  result.state_hash = field.sim().stateHash();
  result.inputs_ran_out = inputs_ran_out;
  result.telemetry = std::move(telemetry);
  result.cars = field.results();
  if (field.control()) result.race = field.control()->classification();
  return result;
}

}  // namespace redline
