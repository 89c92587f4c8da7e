#pragma once
// The proving ground: a flat, unbounded, dry asphalt surface at z = 0, for the instrumented
// tests (accel, brake, skidpad, top speed, drift) and the benchmark.

#include "sim/world/surface.h"

namespace redline {

class PhysicsWorld;

/// Friction of the surface for body contacts (-); tire grip comes from the vehicle model.
inline constexpr double kProvingGroundFriction = 0.9;

void addProvingGround(PhysicsWorld& world);

/// Half the side of the square proving ground of another surface (m): a run-off's grip and drag
/// measured on their own, away from any road.
inline constexpr double kSurfacedGroundHalfSideM = 1000;

/// The proving ground all of `surface`: a flat square static mesh of two triangles, each tagged
/// with it, for a wheel's ray to find. Asphalt is the plane of addProvingGround, as always.
void addProvingGround(PhysicsWorld& world, Surface surface);

}  // namespace redline
