#include "sim/ai/ai_driver.h"

#include <algorithm>

#include "core/units.h"
#include "sim/ai/banked_grip.h"
#include "sim/ai/gear_choice.h"
#include "sim/ai/line_position.h"
#include "sim/ai/pedal_control.h"
#include "sim/ai/target_speed.h"
#include "sim/ai/wide_lift.h"

namespace redline {

AiDriver::AiDriver(const Centerline& centerline, const RacingLine& line, const CarSettings& car,
                   const AiDriverSettings& settings)
    : centerline_(&centerline), line_(&line), car_(car), settings_(settings) {}

DriverInput AiDriver::drive(const VehicleState& s, int index, double lap_distance_m,
                            const std::vector<TrafficCar>& traffic, double dt_s) {
  const Centerline& c = *centerline_;
  const RacingLine& r = *line_;
  const double speed = std::max(0.0, s.forward_speed_mps);
  const LinePosition at = locateOnLine(c, index, s.position);
  const double line_offset = r.offset_m[at.here];
  offset_.joinFrom(at.lateral_m, line_offset);

  TrafficSituation me;
  me.at = at;
  me.lap_distance_m = lap_distance_m;
  me.speed_mps = speed;
  me.line_now_m = line_offset + offset_.joinM();
  me.shift_m = offset_.shiftM();
  const TrafficPlan plan = traffic_.plan(c, r, settings_, car_.chassis.body_width_m, me, traffic, dt_s);
  offset_.update(plan.wanted_shift_m, plan.lo_m, plan.hi_m, line_offset, at.lateral_m, dt_s, settings_);

  DriverInput in;
  in.steer = steering_.steer(c, r, car_, settings_, s, at, speed, offset_.shiftM(), offset_.joinM(), dt_s);
  const double target = targetSpeedMps(c, r, settings_, at, speed, offset_.shiftM(), plan.speed_cap_mps);
  PedalDemand pedals;
  pedals.error_mps = target - speed;
  // The tires' share of the measured cornering and their limit, on the road's banking here.
  const BankedGrip grip = bankedGrip(s.lateral_accel_g * units::kGravity, c[at.index].banking_rad,
                                     r.limits.lateralAccel(speed));
  pedals.drive_share = driveShare(grip.lateral_mps2, grip.limit_mps2);
  pedals.planned_decel_mps2 = plannedDecelMps2(c, r, settings_, at, speed);
  // The closed clutch brakes with the engine too (auto_clutch.cpp): what the brakes need not give.
  pedals.drag_decel_mps2 = r.limits.dragDecel(speed) + r.limits.engineBrakeDecel(speed);
  pedals.full_brake_mps2 = r.limits.full_brake_mps2;
  pedals.grip_decel_mps2 = grip.limit_mps2;
  setPedals(pedals, settings_, in);
  const double lift = wideLiftShare(r, settings_, s, at, speed, me.line_now_m, offset_.shiftM());
  in.throttle = static_cast<float>(in.throttle * (1.0 - lift));
  if (settings_.chooses_gear) in.gear = chooseGear(r.limits, s, settings_.downshift_margin_rpm);
  return in;
}

}  // namespace redline
