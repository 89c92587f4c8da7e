#include "sim/ai/car_limits.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "sim/aero/aero.h"
#include "sim/engine/torque_curve.h"

namespace redline {

double CarLimits::effectiveMu(double v) const {
  if (load_sensitivity <= 0) return peak_mu;
  const double d = downforceN(aero, v) / (mass_kg * units::kGravity);
  double m = peak_mu;
  for (int it = 0; it < 6; ++it) {  // x depends on μ_eff itself: a fixed point, settled in a few.
    const double x = 2 * cg_height_m * m / track_m;
    m = peak_mu * (1 - load_sensitivity * (d + (1 + d) * x * x));
  }
  return m;
}

double CarLimits::lateralAccel(double v) const {
  if (load_sensitivity <= 0) return mu * (mass_kg * units::kGravity + downforceN(aero, v)) / mass_kg;
  const double share = peak_mu > 0 ? mu / peak_mu : 1.0;  // The driver's margin.
  // Each axle gives its share of the cornering force, the share of the weight it carries (the
  // yaw balance: F_y,front·a = F_y,rear·b), but the downforce is split as the car's aero splits
  // it: the axle with less than its weight's share of the downforce runs out first, at
  //   a_y = μ_eff·(m·g·w + D·d) / (m·w)   (w its weight share, d its downforce share).
  // The R8 carries 35 % of its downforce on the front and 44 % of its weight: at 230 km/h its
  // front gives 2 % less than the whole car's grip, and the AI planned for the whole car's and
  // ran wide of Hill Circuit's fast sweep with the wheel at its lock limit.
  const double weight = mass_kg * units::kGravity, down = downforceN(aero, v);
  const double w = std::clamp(front_weight_fraction, 0.05, 0.95);
  const double front = (weight * w + down * downforce_front_share) / (mass_kg * w);
  const double rear = (weight * (1 - w) + down * (1 - downforce_front_share)) / (mass_kg * (1 - w));
  return share * effectiveMu(v) * std::min(front, rear);
}

namespace {
// The gear a shift map at full pedal holds at `v`: the lowest turning the engine under the upshift.
std::size_t gearAt(const CarLimits& l, double v) {
  const double wheel_radps = std::max(0.0, v) / l.wheel_radius_m;
  std::size_t g = 0;
  while (g + 1 < l.overall_ratios.size() && wheel_radps * l.overall_ratios[g] / units::kRpmToRadPerS > l.upshift_rpm) ++g;
  return g;
}
}  // namespace

double CarLimits::acceleratedMassKg(double v) const {
  if (overall_ratios.empty()) return mass_kg;
  const double i = overall_ratios[gearAt(*this, v)];
  return mass_kg + (engine_inertia_kg_m2 * i * i + wheels_inertia_kg_m2) / (wheel_radius_m * wheel_radius_m);
}

double CarLimits::engineForceN(double v) const {
  if (overall_ratios.empty()) return peak_power_W / std::max(v, 1.0);
  const double wheel_radps = std::max(0.0, v) / wheel_radius_m;
  const std::size_t g = gearAt(*this, v);
  // Below idle in 1st the clutch slips and the engine holds its idle speed's torque.
  const double rpm = std::max(idle_rpm, wheel_radps * overall_ratios[g] / units::kRpmToRadPerS);
  return tableTorqueNm(torque_curve, rpm) * overall_ratios[g] * efficiency / wheel_radius_m;
}

double CarLimits::driveAccel(double v) const {
  const double traction = 0.8 * mu * units::kGravity;  // Most of the weight is on driven wheels.
  return std::min(traction, engineForceN(v) / acceleratedMassKg(v)) - dragForceN(aero, v) / mass_kg;
}

double CarLimits::gripDecel(double v) const {
  return effectiveMu(v) * (mass_kg * units::kGravity + downforceN(aero, v)) / mass_kg;
}

double CarLimits::dragDecel(double v) const { return dragForceN(aero, v) / mass_kg; }

double CarLimits::engineBrakeDecel(double v) const {
  if (overall_ratios.empty() || efficiency <= 0) return 0;
  const double i = overall_ratios[gearAt(*this, v)];
  const double rpm = std::max(idle_rpm, std::max(0.0, v) / wheel_radius_m * i / units::kRpmToRadPerS);
  const double friction_Nm = engine_friction_Nm + engine_friction_per_krpm_Nm * rpm / 1000.0;
  return friction_Nm * i / (efficiency * wheel_radius_m * mass_kg);
}

double CarLimits::brakeDecel(double v) const {
  return lateralAccel(v) + dragForceN(aero, v) / mass_kg;
}

CarLimits carLimits(const CarSettings& car, VehicleModel model, double margin) {
  CarLimits l;
  l.mass_kg = car.chassis.totalMassKg();
  const ClassicSettings& c = car.classic;
  const double grip = model == VehicleModel::Classic
                          ? std::min({c.friction_front.grip_mu, c.friction_rear.grip_mu,
                                      c.friction_front.drop_above_g, c.friction_rear.drop_above_g})
                          : std::min(car.front_tire.peak_mu, car.rear_tire.peak_mu);
  l.mu = margin * grip;
  l.peak_mu = grip;
  l.aero = car.aero;
  double power = 0;
  for (double rpm = car.engine.idle_rpm; rpm <= car.engine.limiter_rpm; rpm += 50) {
    power = std::max(power, tableTorqueNm(car.engine.torque_curve, rpm) * rpm * units::kRpmToRadPerS);
  }
  l.peak_power_W = power * car.gearbox.efficiency;
  // Top gear at the limiter.
  const double ratio = car.gearbox.forward_ratios.back() * car.gearbox.final_drive;
  l.full_brake_mps2 = car.brakes.max_torque_Nm / car.rear_wheel.rolling_radius_m / l.mass_kg;
  l.top_speed_mps = car.engine.limiter_rpm * units::kRpmToRadPerS / ratio * car.rear_wheel.rolling_radius_m;
  if (model == VehicleModel::Sim) {
    // The sim model's field drives the shift map (race_field.cpp), which holds the gear this
    // force model assumes; the classic model's automatic keeps the report's rules, which do not
    // come down a gear for a corner.
    for (double r : car.gearbox.forward_ratios) l.overall_ratios.push_back(r * car.gearbox.final_drive);
    l.wheel_radius_m = car.rear_wheel.rolling_radius_m;
    l.efficiency = car.gearbox.efficiency;
    l.upshift_rpm = car.gearbox.upshift_rpm;
    l.idle_rpm = car.engine.idle_rpm;
    l.torque_curve = car.engine.torque_curve;
    l.engine_friction_Nm = car.engine.friction_Nm;
    l.engine_friction_per_krpm_Nm = car.engine.friction_per_krpm_Nm;
    l.load_sensitivity = std::max(car.front_tire.load_sensitivity, car.rear_tire.load_sensitivity);
    l.cg_height_m = car.chassis.cg_height_m;
    l.front_weight_fraction = car.chassis.front_weight_fraction;
    l.downforce_front_share = car.sim.downforce_front_fraction;
    l.track_m = 0.5 * (car.chassis.track_front_m + car.chassis.track_rear_m);
    l.engine_inertia_kg_m2 = car.engine.inertia_kg_m2;
    l.wheels_inertia_kg_m2 = 2 * (car.front_wheel.inertia_kg_m2 + car.rear_wheel.inertia_kg_m2);  // The sim model's engine always uses the table.
  }
  return l;
}

}  // namespace redline
