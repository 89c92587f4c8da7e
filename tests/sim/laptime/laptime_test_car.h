#pragma once
// Cars and paths made by hand for the lap-time tests, with round numbers whose answers are known
// in closed form.

#include <cmath>

#include "core/units.h"
#include "sim/laptime/lap_path.h"
#include "sim/laptime/laptime_car.h"

namespace redline::test {

/// 1000 kg, one gear pulling 500 N·m × 4 / 0.5 m = 4000 N at any speed up to the 10000 rpm
/// limit (130.9 m/s), μ 1.5 at every load (a constant-μ tire, so load transfer costs nothing),
/// no drag, no downforce, no rolling resistance, the centre of mass on the road.
inline LapTimeCar roundNumberCar() {
  LapTimeCar c;
  c.mass_kg = 1000;
  c.front_weight_fraction = 0.5;
  c.cg_height_m = 0;
  c.wheelbase_m = 2.5;
  c.torque_curve = {{0, 500}, {10000, 500}};
  c.idle_rpm = 0;
  c.launch_rpm = 0;
  c.limiter_rpm = 10000;
  c.top_gear_rpm_cap = 10000;
  c.gear_ratios = {1.0};
  c.final_drive = 4;
  c.driveline_efficiency = 1;
  c.wheel_radius_m = 0.5;
  c.front_drive_share = 0.5;
  c.mu = 1.5;
  c.front_tire = c.rear_tire = constantMuTire(1.5);
  c.track_front_m = c.track_rear_m = 1.6;
  c.roll_stiffness_front_share = 0.5;
  c.rolling_resistance = 0;
  c.brake_torque_Nm = 20000;
  c.brake_front_bias = 0.5;
  c.brake_radius_m = 0.5;
  c.drag_area_m2 = 0;
  c.lift_area_m2 = 0;
  c.air_density_kg_m3 = 1.25;
  c.downforce_front_share = 0.5;
  return c;
}

/// A closed circle of radius `r` in `n` equal arcs, driven anticlockwise.
inline LapPath circlePath(double r, int n = 1000) {
  LapPath p;
  p.curvature.assign(static_cast<std::size_t>(n), 1.0 / r);
  p.step_m.assign(static_cast<std::size_t>(n), 2 * units::kPi * r / n);
  return p;
}

/// A level straight of `length_m` in 1 m steps, from a standstill.
inline LapPath straightPath(double length_m) {
  LapPath p;
  const auto n = static_cast<std::size_t>(length_m) + 1;
  p.curvature.assign(n, 0.0);
  p.step_m.assign(n, 1.0);
  p.closed = false;
  p.start_speed_mps = 0;
  return p;
}

/// A stadium: two straights of `straight_m` joined by half circles of radius `r`, in 1 m steps.
inline LapPath stadiumPath(double straight_m, double r) {
  LapPath p;
  const int arc = static_cast<int>(std::lround(units::kPi * r));
  for (int half = 0; half < 2; ++half) {
    for (int i = 0; i < static_cast<int>(straight_m); ++i) {
      p.curvature.push_back(0);
      p.step_m.push_back(1);
    }
    for (int i = 0; i < arc; ++i) {
      p.curvature.push_back(1 / r);
      p.step_m.push_back(units::kPi * r / arc);
    }
  }
  return p;
}

}  // namespace redline::test
