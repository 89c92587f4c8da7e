#pragma once
// Where the classic car's parts sit relative to its centre of mass, derived from the physical
// car (chassis, wheels) and the report's anti-rollover measures. Frame: x right, y forward, z up,
// origin at the centre of mass.
//
// Static sag of a wheel that carries a fraction f of the car's weight, with Bullet's spring
// F = k · M · compression (k per kg of car):   k · M · s = f · M · g   =>   s = f · g / k.
// The hub sits rolling_radius above the ground, the chassis mount a static suspension length
// (rest − s) above the hub. The centre of mass sits cg_lowering below its real height
// (report 8.5), and the physics wheel radius, smaller than the tire, lets the whole car sit
// (rolling − physics radius) lower still, while the wheel is drawn with the tire's radius.

#include <array>

#include "core/vec3.h"
#include "sim/vehicle/car_settings.h"
#include "sim/vehicle/chassis_body.h"

namespace redline {

struct RaycastWheelPlacement {
  Vec3 mount;                   ///< Suspension mount (ray start), relative to the CoM (m).
  double physics_radius_m = 0;  ///< Radius the ray adds below the suspension (m).
  double visual_radius_m = 0;   ///< The tire's rolling radius (m).
  double static_sag_m = 0;      ///< Spring compression at rest on flat ground (m).
  bool front = false;
};

struct RaycastGeometry {
  std::array<RaycastWheelPlacement, 4> wheels;  ///< FL, FR, RL, RR.
  double spawn_height_m = 0;  ///< CoM height above flat ground when resting (m).
  /// The tires as the body's wall-only colliders, FL, FR, RL, RR: each the real tire (rolling
  /// radius, section width) on its hub at rest, its foot on the road.
  std::array<TireCollider, 4> tire_colliders;
};

RaycastGeometry computeRaycastGeometry(const CarSettings& car);

/// Static sag (m) of one wheel on `front` or rear axle; the loader checks it is under the rest
/// length.
double staticSagM(const CarSettings& car, bool front);

}  // namespace redline
