#include "sim/vehicle/raycast_geometry.h"

#include "core/units.h"

namespace redline {

double staticSagM(const CarSettings& car, bool front) {
  const double axle_fraction =
      front ? car.chassis.front_weight_fraction : 1.0 - car.chassis.front_weight_fraction;
  const double stiffness = front ? car.classic.suspension.front.stiffness_per_kg
                                 : car.classic.suspension.rear.stiffness_per_kg;
  return 0.5 * axle_fraction * units::kGravity / stiffness;
}

RaycastGeometry computeRaycastGeometry(const CarSettings& car) {
  const ChassisSettings& c = car.chassis;
  const ClassicAntiRollover& ar = car.classic.anti_rollover;
  const double rest = car.classic.suspension.rest_length_m;
  // CoM height in the real car's geometry, after the report's lowering inside the body.
  const double com_height = c.cg_height_m - ar.cg_lowering_m;

  RaycastGeometry g;
  for (int i = 0; i < 4; ++i) {
    const bool front = i < 2;
    const bool right = (i % 2) == 1;
    const WheelSettings& wheel = front ? car.front_wheel : car.rear_wheel;
    RaycastWheelPlacement& w = g.wheels[static_cast<std::size_t>(i)];
    w.front = front;
    w.visual_radius_m = wheel.rolling_radius_m;
    w.physics_radius_m = front ? ar.physics_radius_front_m : ar.physics_radius_rear_m;
    w.static_sag_m = staticSagM(car, front);
    const double track = front ? c.track_front_m : c.track_rear_m;
    w.mount.x = (right ? 0.5 : -0.5) * track;
    w.mount.y = front ? c.cgToFrontAxleM() : -c.cgToRearAxleM();
    w.mount.z = wheel.rolling_radius_m + (rest - w.static_sag_m) - com_height;
  }

  // Resting, the car sits lower than the real geometry by the radius the physics took away.
  const double radius_drop = 0.5 * ((car.front_wheel.rolling_radius_m - ar.physics_radius_front_m) +
                                    (car.rear_wheel.rolling_radius_m - ar.physics_radius_rear_m));
  g.spawn_height_m = com_height - radius_drop;

  // The tires as a wall meets them. A car tilted φ away from a wall (a bank, its roll) reaches
  // towards it x cos φ − z sin φ from the centre of mass: the tire's foot, low and nearly as wide
  // as the body, leads the body's lower edge and takes the wall's level push below the centre of
  // mass, where it rolls the car towards the wall, not over (design.md, "The classic's bowl
  // rollovers"). The hub stands a rolling radius above the road at the resting height, where
  // the car really sits; the collider stays on the body (it does not follow the suspension),
  // which is close enough for a wall's side push.
  for (int i = 0; i < 4; ++i) {
    const RaycastWheelPlacement& w = g.wheels[static_cast<std::size_t>(i)];
    const WheelSettings& wheel = w.front ? car.front_wheel : car.rear_wheel;
    TireCollider& t = g.tire_colliders[static_cast<std::size_t>(i)];
    t.radius_m = wheel.rolling_radius_m;
    t.half_width_m = 0.5 * wheel.tire_width_m;
    t.centre = {w.mount.x, w.mount.y, wheel.rolling_radius_m - g.spawn_height_m};
  }
  return g;
}

}  // namespace redline
