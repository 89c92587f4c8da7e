#pragma once
// The physical car: body, mass, wheels, steering, brakes, drivetrain layout. Shared by every
// vehicle model. All SI; sources are in data/cars/*.toml next to each value.

#include "sim/vehicle/body_outline.h"

namespace redline {

struct ChassisSettings {
  double mass_kg = 1565.0;              ///< Kerb mass, without driver (kg).
  double driver_mass_kg = 75.0;         ///< The driver aboard, as in every road test (kg).
  double front_weight_fraction = 0.44;  ///< Static load on the front axle / total (-).
  double wheelbase_m = 2.65;            ///< Front to rear axle (m).
  double track_front_m = 1.632;         ///< Between front tire centres (m).
  double track_rear_m = 1.593;          ///< Between rear tire centres (m).
  double body_length_m = 4.43;          ///< Collision body length (m).
  double body_width_m = 1.904;          ///< Collision body width, without mirrors (m).
  double body_height_m = 1.252;         ///< Roof height above the ground (m).
  double ground_clearance_m = 0.12;     ///< Underbody above the ground (m).
  double cg_height_m = 0.47;            ///< Centre of mass above the ground (m).
  BodyOutline outline;                  ///< The shape that meets walls and cars (not its mass).

  /// What the physics carries: the car and its driver (kg).
  [[nodiscard]] double totalMassKg() const { return mass_kg + driver_mass_kg; }
  /// Longitudinal distance from the front axle back to the centre of mass (m).
  [[nodiscard]] double cgToFrontAxleM() const { return (1.0 - front_weight_fraction) * wheelbase_m; }
  /// Longitudinal distance from the centre of mass back to the rear axle (m).
  [[nodiscard]] double cgToRearAxleM() const { return front_weight_fraction * wheelbase_m; }
};

struct WheelSettings {
  double rolling_radius_m = 0.32;  ///< Effective rolling radius of the tire (m): road speed / ω.
  double tire_width_m = 0.235;     ///< Tire section width (m).
  double rim_diameter_m = 0.4572;  ///< Rim diameter (m); 18 in.
  double rim_width_m = 0.2159;     ///< Rim width (m).
  double inertia_kg_m2 = 1.2;      ///< Spin inertia of tire, rim, disc and hub (kg·m²).
};

struct SteeringSettings {
  double max_angle_rad = 0.47;  ///< Road-wheel angle at full lock (rad).
};

struct BrakeSettings {
  double max_torque_Nm = 8000.0;  ///< Total brake torque at full pedal, all wheels (N·m).
  double front_bias = 0.62;       ///< Fraction of that torque on the front axle (-).
  double handbrake_torque_Nm = 2000;  ///< Parking brake on the rear axle, both wheels (N·m).
};


}  // namespace redline
