#pragma once
// Where a car's body touches something this tick (a wall, another car, the road under a
// bottomed or upturned body), for what it shows: sparks on a wall scrape
// (render/passes/effects_emit.h). Plain values only; read by nothing in the physics.

#include "core/vec3.h"

namespace redline {

struct BodyContact {
  bool touching = false;   ///< Some point of the chassis within 1 cm of another body this tick.
  Vec3 point;              ///< The strongest point (largest normal impulse), on the other body (m, world).
  Vec3 normal;             ///< Unit, world: from the other body into the car.
  /// The car's velocity at `point` less the other body's there, less its part along `normal`:
  /// how fast the body scrapes over what it touches (m/s, world).
  Vec3 sliding_velocity_mps;
  double sliding_speed_mps = 0;  ///< |sliding_velocity_mps| (m/s).
  /// The solver's normal impulses this tick over every point of the chassis in touch (N·s).
  double normal_impulse_Ns = 0;
  /// normal_impulse_Ns over the tick's dt: the mean normal force through the tick (N).
  double normal_force_N = 0;
};

}  // namespace redline
