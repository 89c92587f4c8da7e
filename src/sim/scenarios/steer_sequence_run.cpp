#include "sim/scenarios/steer_sequence_run.h"

#include <cmath>

#include "core/units.h"
#include "sim/drivers/path_steering.h"
#include "sim/scenarios/rollover_meter.h"

namespace redline {

SteerSequenceRun runSteerSequence(const Track& track, const CarSettings& car,
                                  const ScenarioOptions& options, const SteerSequenceStart& start,
                                  const std::vector<float>& steer, double settle_s,
                                  const SteerSequenceWatch& watch) {
  Simulation sim(options.tick_hz);
  addTrackToWorld(sim.world(), track);
  sim.addVehicle(options.model, car, track.roadPose(start.centerline_index, start.offset_m));
  DriverInput hold_brake;
  hold_brake.brake = 1.0f;
  for (std::int64_t i = 0, n = sim.clock().ticksIn(0.5); i < n; ++i) sim.step(hold_brake);
  const double speed = start.speed_kmh * units::kKmhToMps;
  sim.vehicle(0).setForwardSpeed(speed);

  SpeedHold hold;
  RolloverMeter meter;
  const std::size_t settle = static_cast<std::size_t>(sim.clock().ticksIn(settle_s));
  for (std::size_t i = 0; i < steer.size() + settle; ++i) {
    DriverInput input;
    input.steer = i < steer.size() ? steer[i] : 0.0f;
    const SpeedHold::Pedals pedals = hold.update(speed, groundSpeedMps(sim.vehicle(0).state()), sim.clock().dt());
    input.throttle = static_cast<float>(pedals.throttle);
    input.brake = static_cast<float>(pedals.brake);
    sim.step(input);
    meter.update(sim);
    if (watch) watch(sim, i);
  }
  SteerSequenceRun run;
  run.max_wheel_lift_mm = meter.maxWheelLiftMm();
  run.rolled = meter.rolled();
  run.min_up_z = meter.minUpZ();
  run.nan_resets = sim.vehicle(0).state().nan_resets;
  return run;
}

}  // namespace redline
