#pragma once
// Settings that only the classic model (the 2008 report's car on btRaycastVehicle) uses.
// Suspension values are in btRaycastVehicle's own units: Bullet multiplies the spring and
// damper terms by the chassis mass, so stiffness is (N/m) per kg of car = 1/s², and damping is
// (N·s/m) per kg = 1/s.

#include "sim/tire/friction_step.h"

namespace redline {

struct ClassicAxleSuspension {
  double stiffness_per_kg = 30.0;    ///< Spring (1/s²): wheel rate = this × car mass (N/m).
  double compression_per_kg = 1.5;   ///< Damping while compressing (1/s).
  double relaxation_per_kg = 2.6;    ///< Damping while extending (1/s).
};

struct ClassicSuspension {
  ClassicAxleSuspension front;
  ClassicAxleSuspension rear;
  double rest_length_m = 0.15;       ///< Spring free length (m); tunable within the bounds.
  double rest_length_min_m = 0.08;   ///< Lower bound for rest_length_m (m), report 4.4.3.
  double rest_length_max_m = 0.30;   ///< Upper bound (m): higher, the car tops the walls.
  double max_travel_m = 0.12;        ///< Suspension travel from rest (m).
  double max_force_N = 25000.0;      ///< Largest spring force one wheel can take (N).
  /// Bump-stop rate past max travel (N/m), as the sim model's stop (raycast_bump_stop.h).
  double bump_stop_N_per_m = 1.0e6;
  double roll_influence = 1.0;       ///< 1 = side forces act at the contact patch (report 4.4.3).
};

/// The report's anti-rollover measures (section 8.5). The visual wheel keeps the tire's radius.
struct ClassicAntiRollover {
  double cg_lowering_m = 0.10;        ///< Centre of mass moved down inside the body (m).
  double physics_radius_front_m = 0.30;  ///< Wheel radius the rays use, front (m).
  double physics_radius_rear_m = 0.30;   ///< Wheel radius the rays use, rear (m).
};

struct ClassicSettings {
  ClassicSuspension suspension;
  FrictionStepSettings friction_front;
  FrictionStepSettings friction_rear;
  ClassicAntiRollover anti_rollover;
  /// The tires' μ falls with load by the car's tire law (raycast_tire_vehicle.h); false gives
  /// Bullet's μ · load at any load.
  bool load_sensitive_tires = true;
  double lateral_accel_filter_s = 0.05;  ///< Time constant of the lateral-g low-pass (s).
  /// The classic model's own shift duration (report 4.4.2: no drive while the gear changes),
  /// in place of gearbox.shift_time_s (s).
  double shift_time_s = 0.45;
};

}  // namespace redline
