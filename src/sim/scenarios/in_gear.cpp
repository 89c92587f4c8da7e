#include "sim/scenarios/in_gear.h"

#include <algorithm>

#include "core/state_hash.h"
#include "core/units.h"
#include "sim/drivers/path_steering.h"
#include "sim/scenarios/straight_run.h"

namespace redline {
namespace {

// The run-up: the car held at a steady speed this far under the first mark, in gear, so that the
// throttle goes from part to full load (and the tires, springs and driveline settle under the
// full drive) before the clock starts. At the 4th-gear rate (~2.7 m/s²) 2 mph takes ~0.3 s, in
// 6th (~1.3 m/s²) ~0.7 s: the engine's torque follows the pedal well within that.
constexpr double kRunUpBelowMps = 2.0 * units::kMphToMps;
constexpr double kRunUpHoldS = 2.0;
// Shifting up at rest with the brake held: each shift takes the gearbox's shift time; this
// bounds the wait.
constexpr double kMaxGearSelectS = 5.0;
// A car that cannot reach the second mark (too little power for the gear) gives up here.
constexpr double kMaxRunS = 60.0;

double crossingTime(double t0, double v0, double t1, double v1, double target) {
  return t0 + (t1 - t0) * (target - v0) / (v1 - v0);
}

// Selects `gear` from rest, one Up request per completed shift, with the brake held.
void selectGear(ProvingGroundRig& rig, int gear) {
  const double until = rig.time() + kMaxGearSelectS;
  while (rig.time() < until && (rig.state().gear != gear || rig.state().shifting)) {
    DriverInput input;
    input.brake = 1.0f;
    if (!rig.state().shifting && rig.state().gear < gear) input.gear = GearRequest::Up;
    if (!rig.state().shifting && rig.state().gear > gear) input.gear = GearRequest::Down;
    rig.step(input);
  }
}

}  // namespace

InGearRun runInGear(const CarSettings& car, const ScenarioOptions& options, int gear,
                    double from_mps, double to_mps) {
  // The gear is the driver's: the manual box changes only on request, so it stays in `gear`.
  CarSettings held = car;
  held.gearbox.mode = ShiftMode::Manual;
  ProvingGroundRig rig(held, options);
  rig.settle();
  selectGear(rig, gear);

  InGearRun run;
  run.gear = gear;
  run.from_mps = from_mps;
  run.to_mps = to_mps;
  if (rig.state().gear != gear) {
    // A car without this gear (a five-speed asked for 6th) has no such figure.
    run.min_gear = run.max_gear = rig.state().gear;
    run.state_hash = rig.stateHash();
    return run;
  }
  runUpStraight(rig, from_mps - kRunUpBelowMps, kRunUpHoldS);
  run.min_gear = run.max_gear = rig.state().gear;
  std::optional<double> started_s;
  double last_t = rig.time(), last_v = rig.state().forward_speed_mps;
  double last_rpm = rig.state().engine_rpm;
  while (rig.time() < kMaxRunS) {
    DriverInput input;
    input.throttle = 1.0f;
    input.steer = static_cast<float>(steerAlongLine(rig.state(), {0, 0, 0}, 0.0));
    rig.step(input);

    const VehicleState& s = rig.state();
    const double t = rig.time();
    const double v = s.forward_speed_mps;
    if (!started_s && v >= from_mps && last_v < from_mps) {
      started_s = crossingTime(last_t, last_v, t, v, from_mps);
      run.rpm_from = last_rpm + (s.engine_rpm - last_rpm) * (*started_s - last_t) / (t - last_t);
      run.min_gear = run.max_gear = s.gear;
    } else if (started_s) {
      run.min_gear = std::min(run.min_gear, s.gear);
      run.max_gear = std::max(run.max_gear, s.gear);
      run.shifted = run.shifted || s.shifting;
      run.speed_monotonic = run.speed_monotonic && v >= last_v;
    }
    if (started_s && v >= to_mps && last_v < to_mps) {
      const double end_s = crossingTime(last_t, last_v, t, v, to_mps);
      run.rpm_to = last_rpm + (s.engine_rpm - last_rpm) * (end_s - last_t) / (t - last_t);
      run.time_s = end_s - *started_s;
      break;
    }
    last_t = t;
    last_v = v;
    last_rpm = s.engine_rpm;
  }
  run.state_hash = rig.stateHash();
  return run;
}

InGearResult runInGearTests(const CarSettings& car, const ScenarioOptions& options) {
  InGearResult r;
  r.fourth_50_70_mph = runInGear(car, options, 4, 50 * units::kMphToMps, 70 * units::kMphToMps);
  r.sixth_110_130_mph = runInGear(car, options, 6, 110 * units::kMphToMps, 130 * units::kMphToMps);
  StateHash h;
  h.add(r.fourth_50_70_mph.state_hash);
  h.add(r.sixth_110_130_mph.state_hash);
  r.state_hash = h.value();
  return r;
}

}  // namespace redline
