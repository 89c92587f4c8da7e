#include "sim/laptime/laptime_car.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/units.h"
#include "sim/engine/torque_curve.h"
#include "sim/tire/brush_tire.h"

namespace redline {
namespace {

// Equation 1 sampled this finely is within 0.1 N·m of the parabola between samples.
constexpr double kPolynomialSampleRpm = 250;

std::vector<TorquePoint> fullLoadCurve(const EngineSettings& engine, VehicleModel model) {
  if (model == VehicleModel::Sim || engine.torque_source == TorqueSource::Table) return engine.torque_curve;
  std::vector<TorquePoint> curve;
  for (double rpm = engine.idle_rpm; rpm < engine.limiter_rpm; rpm += kPolynomialSampleRpm) {
    curve.push_back({rpm, polynomialTorqueNm(engine.polynomial, rpm)});
  }
  curve.push_back({engine.limiter_rpm, polynomialTorqueNm(engine.polynomial, engine.limiter_rpm)});
  return curve;
}

Error carError(const std::string& key, const std::string& expected, double got) {
  Error e;
  e.key = key;
  e.expected = expected;
  e.got = std::to_string(got);
  return e;
}

bool positive(double x) { return x > 0 && std::isfinite(x); }

}  // namespace

TireSettings constantMuTire(double mu) {
  TireSettings t;
  t.peak_mu = t.slide_mu = mu;
  t.load_sensitivity = 0;
  return t;
}

LapTimeCar lapTimeCarFor(const CarSettings& car, VehicleModel model) {
  LapTimeCar c;
  c.mass_kg = car.chassis.totalMassKg();
  c.front_weight_fraction = car.chassis.front_weight_fraction;
  c.cg_height_m = car.chassis.cg_height_m;
  c.wheelbase_m = car.chassis.wheelbase_m;
  c.track_front_m = car.chassis.track_front_m;
  c.track_rear_m = car.chassis.track_rear_m;

  c.torque_curve = fullLoadCurve(car.engine, model);
  c.idle_rpm = car.engine.idle_rpm;
  c.launch_rpm = std::max(car.clutch.launch_rpm, car.engine.idle_rpm);
  c.limiter_rpm = car.engine.limiter_rpm;
  c.top_gear_rpm_cap = car.gearbox.top_gear_rpm_cap;
  c.gear_ratios = car.gearbox.forward_ratios;
  c.final_drive = car.gearbox.final_drive;
  c.driveline_efficiency = car.gearbox.efficiency;
  c.shift_time_s = model == VehicleModel::Sim ? car.gearbox.shift_time_s : car.classic.shift_time_s;
  switch (car.drivetrain.layout) {
    case DriveLayout::RearWheel: c.front_drive_share = 0; break;
    case DriveLayout::FrontWheel: c.front_drive_share = 1; break;
    case DriveLayout::AllWheel: c.front_drive_share = car.drivetrain.front_drive_fraction; break;
  }
  c.wheel_radius_m = c.front_drive_share >= 1 ? car.front_wheel.rolling_radius_m : car.rear_wheel.rolling_radius_m;
  if (model == VehicleModel::Sim) {
    c.engine_inertia_kg_m2 = car.engine.inertia_kg_m2;
    const auto wheel = [](const WheelSettings& w) { return w.inertia_kg_m2 / (w.rolling_radius_m * w.rolling_radius_m); };
    c.wheels_equivalent_mass_kg = 2 * wheel(car.front_wheel) + 2 * wheel(car.rear_wheel);
    c.front_diff = car.drivetrain.front_diff;
    c.rear_diff = car.drivetrain.rear_diff;
  }

  const double weight_N = c.mass_kg * units::kGravity;
  const double front_share = c.front_weight_fraction;
  if (model == VehicleModel::Sim) {
    const double mu_front = peakMu(car.front_tire, 0.5 * front_share * weight_N);
    const double mu_rear = peakMu(car.rear_tire, 0.5 * (1 - front_share) * weight_N);
    c.mu = front_share * mu_front + (1 - front_share) * mu_rear;
    c.front_tire = car.front_tire;
    c.rear_tire = car.rear_tire;
    c.tires_slip = true;
    const auto roll = [](const SuspensionSettings& s, double track_m) {
      return (0.5 * s.spring_N_per_m + s.anti_roll_N_per_m) * track_m * track_m;
    };
    const double front = roll(car.sim.front_suspension, c.track_front_m);
    const double rear = roll(car.sim.rear_suspension, c.track_rear_m);
    c.roll_stiffness_front_share = front + rear > 0 ? front / (front + rear) : front_share;
  } else {
    const ClassicSettings& k = car.classic;
    c.mu = std::min({k.friction_front.grip_mu, k.friction_rear.grip_mu, k.friction_front.drop_above_g,
                     k.friction_rear.drop_above_g});
    // Bullet grips μ times the load; with load_sensitive_tires the raycast vehicle scales that μ
    // by the car's tire law, μ·peakMu(tire, Fz)/peak_mu (raycast_tire_vehicle.h): the same law
    // with its peak at the friction step's μ.
    const double grip = std::min(k.friction_front.grip_mu, k.friction_rear.grip_mu);
    const auto scaled = [&](const TireSettings& tire) {
      if (!k.load_sensitive_tires || !(tire.peak_mu > 0)) return constantMuTire(grip);
      TireSettings t = tire;
      t.slide_mu = tire.slide_mu * grip / tire.peak_mu;
      t.peak_mu = grip;
      return t;
    };
    c.front_tire = scaled(car.front_tire);
    c.rear_tire = scaled(car.rear_tire);
    c.lateral_accel_cap_mps2 = std::min(k.friction_front.drop_above_g, k.friction_rear.drop_above_g) * units::kGravity;
    const double front = k.suspension.front.stiffness_per_kg * c.track_front_m * c.track_front_m;
    const double rear = k.suspension.rear.stiffness_per_kg * c.track_rear_m * c.track_rear_m;
    c.roll_stiffness_front_share = front + rear > 0 ? front / (front + rear) : front_share;
  }
  c.rolling_resistance = front_share * car.front_tire.rolling_resistance_coefficient +
                         (1 - front_share) * car.rear_tire.rolling_resistance_coefficient;
  c.brake_torque_Nm = car.brakes.max_torque_Nm;
  c.brake_front_bias = car.brakes.front_bias;
  c.front_wheel_radius_m = car.front_wheel.rolling_radius_m;
  c.rear_wheel_radius_m = car.rear_wheel.rolling_radius_m;
  c.brake_radius_m = 0.5 * (car.front_wheel.rolling_radius_m + car.rear_wheel.rolling_radius_m);

  c.drag_area_m2 = car.aero.drag_coefficient * car.aero.frontal_area_m2;
  c.lift_area_m2 = car.aero.downforce_coefficient * car.aero.frontal_area_m2;
  c.air_density_kg_m3 = car.aero.air_density_kg_m3;
  c.downforce_front_share = model == VehicleModel::Sim ? car.sim.downforce_front_fraction : front_share;
  return c;
}

Result<bool> checkLapTimeCar(const LapTimeCar& car) {
  const std::pair<const char*, double> positives[] = {
      {"mass_kg", car.mass_kg},          {"wheel_radius_m", car.wheel_radius_m},
      {"final_drive", car.final_drive},  {"driveline_efficiency", car.driveline_efficiency},
      {"mu", car.mu},                    {"limiter_rpm", car.limiter_rpm},
      {"wheelbase_m", car.wheelbase_m},  {"air_density_kg_m3", car.air_density_kg_m3},
      {"brake_radius_m", car.brake_radius_m}, {"track_front_m", car.track_front_m},
      {"track_rear_m", car.track_rear_m},       {"front_tire.peak_mu", car.front_tire.peak_mu},
      {"rear_tire.peak_mu", car.rear_tire.peak_mu},
      {"front_tire.nominal_load_N", car.front_tire.nominal_load_N},
      {"rear_tire.nominal_load_N", car.rear_tire.nominal_load_N}};
  for (const auto& [key, value] : positives) {
    if (!positive(value)) return carError(std::string("car.") + key, "a finite number > 0", value);
  }
  if (!(car.lateral_accel_cap_mps2 > 0)) {
    return carError("car.lateral_accel_cap_mps2", "a number > 0 (+inf: none)", car.lateral_accel_cap_mps2);
  }
  if (car.torque_curve.empty()) {
    Error e;
    e.key = "car.torque_curve";
    e.expected = "at least one (rpm, N·m) point";
    e.got = "none";
    return e;
  }
  if (car.gear_ratios.empty()) {
    Error e;
    e.key = "car.gear_ratios";
    e.expected = "at least one forward gear";
    e.got = "none";
    return e;
  }
  for (std::size_t i = 0; i < car.gear_ratios.size(); ++i) {
    if (!positive(car.gear_ratios[i])) {
      return carError("car.gear_ratios[" + std::to_string(i) + "]", "a ratio > 0", car.gear_ratios[i]);
    }
  }
  const std::pair<const char*, double> shares[] = {{"front_weight_fraction", car.front_weight_fraction},
                                                   {"front_drive_share", car.front_drive_share},
                                                   {"brake_front_bias", car.brake_front_bias},
                                                   {"downforce_front_share", car.downforce_front_share},
                                                   {"roll_stiffness_front_share", car.roll_stiffness_front_share}};
  for (const auto& [key, value] : shares) {
    if (!(value >= 0 && value <= 1)) return carError(std::string("car.") + key, "a share from 0 to 1", value);
  }
  const std::pair<const char*, double> non_negative[] = {{"cg_height_m", car.cg_height_m},
                                                         {"rolling_resistance", car.rolling_resistance},
                                                         {"brake_torque_Nm", car.brake_torque_Nm},
                                                         {"drag_area_m2", car.drag_area_m2},
                                                         {"engine_inertia_kg_m2", car.engine_inertia_kg_m2},
                                                         {"shift_time_s", car.shift_time_s},
                                                         {"wheels_equivalent_mass_kg", car.wheels_equivalent_mass_kg},
                                                         {"lift_area_m2", car.lift_area_m2},
                                                         {"front_tire.load_sensitivity", car.front_tire.load_sensitivity},
                                                         {"rear_tire.load_sensitivity", car.rear_tire.load_sensitivity}};
  for (const auto& [key, value] : non_negative) {
    if (!(value >= 0 && std::isfinite(value))) return carError(std::string("car.") + key, "a finite number >= 0", value);
  }
  return true;
}

}  // namespace redline
