#pragma once
// What the car can do, as the AI's plan reckons it: grip (with the downforce), drive force
// (through the gears, less drag) and braking. The speed profile (speed_profile.h) plans with it;
// the pedals (pedal_control.h) keep the throttle inside its friction circle.

#include <vector>

#include "sim/aero/aero_settings.h"
#include "sim/engine/engine_settings.h"
#include "sim/vehicle/car_settings.h"
#include "sim/vehicle/vehicle_model.h"

namespace redline {

struct CarLimits {
  double mass_kg = 0;
  double mu = 1.0;              ///< Usable friction (-): the tires' peak, less a margin.
  double peak_mu = 1.0;         ///< The tires' peak friction, with no margin (-).
  /// The sim model's brush tire loses grip with load, μ(Fz) = μ₀·(1 − s·(Fz/Fz₀ − 1)) with
  /// Fz₀ the static load (tire_settings.h). Cornering moves load x = ΔF/F = 2·h·μ/t from the
  /// inner wheels to the outer, and downforce adds d = DF/(m·g) to all four, so an axle's grip is
  ///   μ_eff = μ₀·(1 − s·(d + (1 + d)·x²))
  /// (Σμᵢ·Fzᵢ over a pair of wheels at F·(1+d)·(1 ± x)): at 1 g on the R8, 0.944 of the peak.
  /// 0: no load sensitivity (the classic model's friction step).
  double load_sensitivity = 0;
  double cg_height_m = 0.5;
  double track_m = 1.6;         ///< Mean of the two axles' (m).
  double peak_power_W = 0;      ///< At the wheels (W).
  double top_speed_mps = 80;    ///< Gearing or drag limit (m/s).
  /// What full brake pedal alone decelerates the car by, short of the tires' grip: the brakes'
  /// torque at the wheels' radius over the mass (m/s²). The pedals' feed-forward divides by it.
  double full_brake_mps2 = 10;
  AeroSettings aero;
  /// Where set (the sim model), the drive force is the engine's through the gear the car is in,
  /// not its peak power at every speed: F = T(rpm)·i·η/r in the lowest gear turning the engine
  /// under the upshift point (the one a shift map at full pedal holds, and the one with the most
  /// force). Empty: the peak-power bound P/v (the classic model's plan, as measured with it).
  std::vector<double> overall_ratios;  ///< Each forward gear's ratio times the final drive (-).
  double wheel_radius_m = 0.34;
  double efficiency = 1.0;
  double upshift_rpm = 8000;
  double idle_rpm = 1000;
  /// The spinning parts as mass: the engine's inertia through the gear, J·i²/r², and the four
  /// wheels', ΣJ/r² (kg). In 2nd the engine alone adds 190 kg to the R8's 1640; a plan without
  /// them had the car out of every bend 5-9 km/h faster than it could be.
  double engine_inertia_kg_m2 = 0;
  double wheels_inertia_kg_m2 = 0;
  std::vector<TorquePoint> torque_curve;  ///< Full load, the sim model's engine's (N·m by rpm).
  /// The engine's closed-throttle friction, T_f = friction + per_krpm·rpm/1000 (N·m), which the
  /// closed clutch feeds back through the gear as engine braking (engine_settings.h).
  double engine_friction_Nm = 0;
  double engine_friction_per_krpm_Nm = 0;
  /// How the load sits on the axles (the sim model's; lateralAccel takes the axle that runs out
  /// of grip first).
  double front_weight_fraction = 0.5;  ///< Static front axle load / total (-).
  double downforce_front_share = 0.5;  ///< Front axle's share of the downforce (-).

  [[nodiscard]] double lateralAccel(double speed_mps) const;
  /// μ_eff above at this speed, before the driver's margin (-).
  [[nodiscard]] double effectiveMu(double speed_mps) const;
  [[nodiscard]] double driveAccel(double speed_mps) const;
  /// The engine's force at the wheels at this speed, before traction (N).
  [[nodiscard]] double engineForceN(double speed_mps) const;
  /// The mass the engine accelerates in the gear it drives at this speed, spinning parts and all (kg).
  [[nodiscard]] double acceleratedMassKg(double speed_mps) const;
  [[nodiscard]] double brakeDecel(double speed_mps) const;
  /// The deceleration the tires' peak grip gives at this speed, with the downforce (m/s²).
  [[nodiscard]] double gripDecel(double speed_mps) const;
  /// Drag alone, as a deceleration (m/s²).
  [[nodiscard]] double dragDecel(double speed_mps) const;
  /// Engine braking with the throttle closed, in the gear the shift map holds (m/s²): the
  /// friction through the gear, driven backwards through the gearbox, T_f·i/(η·r·m). 0 where
  /// the plan has no gears (the classic model).
  [[nodiscard]] double engineBrakeDecel(double speed_mps) const;
};

/// The car's limits under `model`; `margin` (< 1) is the share of the grip the driver uses. The
/// classic model's grip is its friction step's: it slides above drop_above_g.
CarLimits carLimits(const CarSettings& car, VehicleModel model, double margin);

}  // namespace redline
