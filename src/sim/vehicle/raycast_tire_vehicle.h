#pragma once
// btRaycastVehicle with the two parts of a real wheel that Bullet's leaves out, added where Bullet
// applies its own suspension force, after the rays and before the tires (updateFriction):
//
//   bump stop         raycast_bump_stop.h: the body rests on the stop past max travel, not on
//                     its floor; the stop's force is load on the tire.
//   load sensitivity  a tire's friction coefficient falls as its load rises, the car's own tire
//                     law (brush_tire.h, the sim model's):  μ(Fz) = μ · f(Fz) with
//                     f = max(½ slide/peak, 1 − s (Fz/Fz0 − 1)), μ the report's step-function
//                     value (friction_step.h) at the tire's nominal load Fz0.
//
// Without the second, Bullet's tire holds μ · Fz however large Fz grows: in a wall hit the loaded
// wheel's spring, damper and stop reached 25–40 kN, ten times its static load, and its side
// impulse at the road, with the wall's at the body's lower edge, rolled the car over (issue 16's
// rollover soak, 12 in 1000 sequences). A real tire at ten times its load gives less than half
// its grip per newton; the same R8 tire in the sim model does.

#include <array>

#include <BulletDynamics/Vehicle/btRaycastVehicle.h>

#include "sim/tire/tire_settings.h"

namespace redline {

struct RaycastTireSettings {
  double bump_stop_N_per_m = 0;  ///< 0: Bullet's clamp alone.
  TireSettings front_tire;       ///< Load sensitivity of the front axle's tires.
  TireSettings rear_tire;
  bool load_sensitive = true;
};

class RaycastTireVehicle final : public btRaycastVehicle {
 public:
  RaycastTireVehicle(const btVehicleTuning& tuning, btRigidBody* chassis,
                     btVehicleRaycaster* raycaster)
      : btRaycastVehicle(tuning, chassis, raycaster) {}

  void setTires(const RaycastTireSettings& tires) { tires_ = tires; }

  void updateFriction(btScalar time_step) override;

 private:
  RaycastTireSettings tires_;
};

/// f(Fz) above: the share of its nominal-load friction a tire keeps at `load_N`.
double loadSensitivityFactor(const TireSettings& tire, double load_N);

}  // namespace redline
